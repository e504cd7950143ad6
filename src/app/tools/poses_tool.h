#pragma once
// The Poses dock (weld settings per seam and for all, each edit one undo step)
// and File > Export robot program (RAPID, URScript, CSV, the poses file) for the
// kept seams in the lines table's order.
#include <vector>

#include "app/program_export.h"
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class PosesPanel;
class ProgramExportDialog;

class PosesTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit PosesTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;
  void activate() override;
  PosesPanel* panel() { return panel_; }
  // The open export dialog (for the tests), or null.
  ProgramExportDialog* exportDialog() const { return dialog_; }
  // The line uids in the lines table's order (its sort; rows its filter hides too).
  std::vector<int> tableOrder() const;
  // Writes the program; false with the reason shown to the operator.
  bool exportProgram(ProgramRequest request);

 private:
  QAction* export_ = nullptr;
  PosesPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
  ProgramExportDialog* dialog_ = nullptr;
};

}  // namespace seamline::app
