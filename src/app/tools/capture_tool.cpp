#include "app/tools/capture_tool.h"

#include <QAction>
#include <QMainWindow>

#include "app/dialogs/capture_dialog.h"
#include "app/dialogs/robot_pose_grabs.h"
#include "app/workbench.h"

namespace seamline::app {

CaptureTool::CaptureTool(const ToolContext& context) : WorkbenchTool(context) {
  open_ = makeAction("actionCapture", tr("Ca&pture..."), "Ctrl+G", ":/icons/capture.svg",
                     tr("Capture a cloud from a sensor, the simulator or a recording (live preview, grab, record)"));
  connect(open_, &QAction::triggered, this, &CaptureTool::activate);
}

QList<ToolAction> CaptureTool::actions() { return {{open_, MenuId::File, 12, 11}}; }

CaptureDialog* CaptureTool::dialog() {
  if (!dialog_) {
    dialog_ = new CaptureDialog(workbench(), window());
    connect(dialog_, &CaptureDialog::logMessage, workbench()->notices(), &Notices::logMessage);
    // Captures side by side are told apart by colour; merged, they show their own.
    // Through the view tool's actions (by name), so its menu and box follow.
    connect(dialog_->robotPoses(), &RobotPoseGrabs::showCaptures, this, [this](bool sideBySide) {
      if (auto* a = window()->findChild<QAction*>(sideBySide ? "actionColorCapture" : "actionColorRgb")) a->trigger();
    });
  }
  return dialog_;
}

void CaptureTool::activate() { present(dialog()); }

void CaptureTool::deactivate() {
  if (dialog_) dialog_->close();
}

}  // namespace seamline::app
