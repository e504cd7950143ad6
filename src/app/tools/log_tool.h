#pragma once
// The Log dock: every notice of the workbench's jobs and tools.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class LogPanel;

class LogTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit LogTool(const ToolContext& context);
  QList<ToolDock> docks() override;
  LogPanel* panel() { return panel_; }

 private:
  LogPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
};

}  // namespace seamline::app
