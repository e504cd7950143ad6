#pragma once
// Edit > Undo and Redo, and the History dock (every step of the session's undo stack).
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class HistoryTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit HistoryTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;

 private:
  QAction *undo_ = nullptr, *redo_ = nullptr;
  QDockWidget* dock_ = nullptr;
};

}  // namespace seamline::app
