#pragma once
// The line tools: the Inspector dock (every tool by typed values), the Edit
// menu's line tools with their keys (split, merge, trim, snap, delete, add a
// line by two clicks, select all), and the edits made by hand in the view
// (drags, the two clicks of a new line), each one undo step.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class InspectorPanel;

class LineEditTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit LineEditTool(const ToolContext& context);
  QList<ToolAction> actions() override { return actions_; }
  QList<ToolDock> docks() override;
  void activate() override;
  InspectorPanel* panel() { return panel_; }

 private:
  QList<ToolAction> actions_;
  InspectorPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
};

}  // namespace seamline::app
