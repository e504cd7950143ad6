#pragma once
// The running job in the status bar: its title and progress, and Cancel (the
// button, Detect > Cancel, Esc), whichever job it is.
#include "app/tools/workbench_tool.h"

class QProgressBar;
class QToolButton;

namespace seamline::app {

class JobsTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit JobsTool(const ToolContext& context);
  QList<ToolAction> actions() override;

 private:
  QAction* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* button_ = nullptr;
};

}  // namespace seamline::app
