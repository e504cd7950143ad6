#pragma once
// Edit > Pass-through box: the pass-through limits as a box in the view and the
// Pass-through dock, the points outside greyed live (the engine's own
// pass-through), Apply writing them into the parameters and re-detecting.
#include <Eigen/Geometry>

#include "app/tools/workbench_tool.h"

namespace seamline::app {

class PassThroughPanel;

class PassThroughTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit PassThroughTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;
  void activate() override;
  void deactivate() override;
  PassThroughPanel* panel() { return panel_; }

 private:
  void preview();
  void fromParameters();

  QAction* toggle_ = nullptr;
  PassThroughPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
};

}  // namespace seamline::app
