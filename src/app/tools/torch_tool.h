#pragma once
// The torch along the seams (issue 24, items 2 and 7): the Torch dock (Check
// clearance, what it found, Apply suggestion, a slider along the seam), the
// torch drawn in the 3D view at the slider's pose with every pose's axis, and
// the lines table's Clearance column. The check runs as a job; once asked for,
// it runs again after every change of the seams or their weld settings.
#include <QTimer>

#include <memory>

#include "app/tools/workbench_tool.h"
#include "app/torch_check.h"

class QDockWidget;

namespace seamline::app {

class TorchActor;
class TorchBox;

class TorchTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit TorchTool(const ToolContext& context);
  ~TorchTool() override;
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;
  void activate() override;

  TorchBox* box() const { return box_; }
  TorchActor* actor() const { return actor_.get(); }
  const TorchCheck& check() const { return check_; }
  // The seam the box and the view show: the first selected kept seam, else the first kept one; -1: none.
  int shownSeam() const;
  // Starts the check as a job; false (the reason in the box) while another job runs.
  bool checkClearance();
  // The shown seam's suggested angles become its own settings: one undo step.
  bool applySuggestion();

 private:
  void refresh();
  void show();
  void showPose(int index);
  void updateTable();

  std::unique_ptr<TorchActor> actor_;
  TorchBox* box_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QAction* check_action_ = nullptr;
  TorchCheck check_;
  bool wanted_ = false;  // Check was asked for: changes check again
  int generation_ = 0;   // of the seams and settings the check was made for
  QTimer recheck_;
};

}  // namespace seamline::app
