#include "app/tools/help_tool.h"

#include <QAction>
#include <QCoreApplication>
#include <QMainWindow>
#include <QMessageBox>

#include "app/dialogs/help_dialogs.h"

namespace seamline::app {

HelpTool::HelpTool(const ToolContext& context) : WorkbenchTool(context) {
  QAction* guide = makeAction("actionUserGuide", tr("&User guide"), "F1");
  connect(guide, &QAction::triggered, this, [this] {
    auto* dialog = window()->findChild<UserGuideDialog*>();
    if (!dialog) dialog = new UserGuideDialog(window());
    dialog->show();
    dialog->raise();
  });
  QAction* keys = makeAction("actionKeyboard", tr("&Keyboard shortcuts"));
  connect(keys, &QAction::triggered, this, [this] {
    auto* dialog = new KeyboardDialog(window(), window());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
  });
  QAction* about = makeAction("actionAbout", tr("&About Seamline"));
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(
        window(), tr("About Seamline"),
        tr("<b>Seamline %1</b><p>Finds weld seams in 3D captures of a workpiece and exports them for the "
           "robot's path planner.</p><p>Mouse: left drag rotates, middle drag (or Shift+left) pans, "
           "wheel or right drag zooms; a click selects a line or shows a point.</p>")
            .arg(QCoreApplication::applicationVersion()));
  });
  actions_ = {{guide, MenuId::Help, 10}, {keys, MenuId::Help, 11}, {about, MenuId::Help, 20}};
}

}  // namespace seamline::app
