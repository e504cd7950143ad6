#pragma once
// Help > User guide (F1), Keyboard shortcuts (built from the window's actions) and About.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class HelpTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit HelpTool(const ToolContext& context);
  QList<ToolAction> actions() override { return actions_; }

 private:
  QList<ToolAction> actions_;
};

}  // namespace seamline::app
