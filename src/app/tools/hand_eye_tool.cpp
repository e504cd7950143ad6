#include "app/tools/hand_eye_tool.h"

#include <QAction>
#include <QMainWindow>

#include "app/dialogs/hand_eye_dialog.h"

namespace seamline::app {

HandEyeTool::HandEyeTool(const ToolContext& context) : WorkbenchTool(context) {
  open_ = makeAction("actionHandEye", tr("&Hand-eye calibration..."), {}, ":/icons/calibration.svg",
                     tr("Where the camera sits on the robot's flange (or a fixed camera in the base), from robot "
                        "poses and a calibration target"));
  connect(open_, &QAction::triggered, this, &HandEyeTool::activate);
}

QList<ToolAction> HandEyeTool::actions() { return {{open_, MenuId::Tools, 21}}; }

HandEyeDialog* HandEyeTool::dialog() {
  if (!dialog_) dialog_ = new HandEyeDialog(workbench(), window());
  return dialog_;
}

void HandEyeTool::activate() { present(dialog()); }

void HandEyeTool::deactivate() {
  if (dialog_) dialog_->close();
}

}  // namespace seamline::app
