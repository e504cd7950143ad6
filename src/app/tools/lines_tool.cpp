#include "app/tools/lines_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>

#include "app/dialogs/export_dialog.h"
#include "app/panels/lines_panel.h"
#include "app/workbench.h"

namespace seamline::app {

LinesTool::LinesTool(const ToolContext& context) : WorkbenchTool(context) {
  Session* s = workbench()->session();
  panel_ = new LinesPanel(s, window());
  dock_ = makeDock("linesDock", tr("Lines"), panel_);
  dock_->setMinimumWidth(360);
  connect(panel_, &LinesPanel::keepRequested, workbench()->edits(), &LineEdits::setKept);
  connect(panel_, &LinesPanel::pathKeepRequested, workbench()->pathEdits(), &PathEdits::setKept);
  // The View menu's action (ViewTool), so the two do the same.
  connect(panel_, &LinesPanel::lookAlongRequested, this, [this] {
    if (auto* look = window()->findChild<QAction*>("actionLookAlong")) look->trigger();
  });
  export_ = makeAction("actionExportLines", tr("&Export lines..."), "Ctrl+E", ":/icons/export.svg",
                       tr("Write the lines file for the path planner"));
  connect(export_, &QAction::triggered, this, [this, s] {
    auto* dialog = new ExportDialog(*s, window());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { workbench()->edits()->exportLines(dialog->request()); });
    dialog->open();
  });
  connect(s, &Session::linesChanged, this, [this, s] { export_->setEnabled(!s->lines().empty()); });
  export_->setEnabled(false);
}

QList<ToolAction> LinesTool::actions() { return {{export_, MenuId::File, 30, 30}}; }

QList<ToolDock> LinesTool::docks() { return {{dock_, Qt::RightDockWidgetArea, {}, {}}}; }

void LinesTool::activate() {
  dock_->show();
  dock_->raise();
}

}  // namespace seamline::app
