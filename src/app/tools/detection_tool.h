#pragma once
// Detect > Detect seams, and the Parameters dock (every parameter of the edge
// pipeline from the parameter table; Defaults, Load..., Save...).
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class ParametersPanel;

class DetectionTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit DetectionTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;
  void activate() override;
  ParametersPanel* panel() { return panel_; }

 private:
  QAction* detect_ = nullptr;
  ParametersPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
};

}  // namespace seamline::app
