#pragma once
// The Lines dock (the table of lines, in step with the view's selection; Keep
// and Drop) and File > Export lines.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class LinesPanel;

class LinesTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit LinesTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;
  void activate() override;
  LinesPanel* panel() { return panel_; }

 private:
  QAction* export_ = nullptr;
  LinesPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
};

}  // namespace seamline::app
