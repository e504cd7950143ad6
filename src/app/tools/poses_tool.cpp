#include "app/tools/poses_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QPointer>
#include <QSortFilterProxyModel>
#include <QTableView>

#include "app/commands/set_weld_settings_command.h"
#include "app/dialogs/program_export_dialog.h"
#include "app/main_window.h"
#include "app/panels/lines_model.h"
#include "app/panels/lines_panel.h"
#include "app/panels/poses_panel.h"
#include "app/workbench.h"
#include "core/errors.h"
#include "poses/program_files.h"

namespace seamline::app {

PosesTool::PosesTool(const ToolContext& context) : WorkbenchTool(context) {
  Session* s = workbench()->session();
  panel_ = new PosesPanel(s, window());
  dock_ = makeDock("posesDock", tr("Poses"), panel_, true);
  connect(panel_, &PosesPanel::changeRequested, this, [s](const WeldSettings& after, const QString& text) {
    s->undoStack()->push(new SetWeldSettingsCommand(s, after, text));
  });
  export_ = makeAction("actionExportProgram", tr("Export robot &program..."), "Ctrl+Shift+E", ":/icons/export.svg",
                       tr("Write a RAPID, URScript or CSV program, or the poses file, for the kept seams"));
  connect(export_, &QAction::triggered, this, [this, s] {
    dialog_ = new ProgramExportDialog(*s, window());
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    QPointer<ProgramExportDialog> dialog = dialog_;
    connect(dialog_, &QDialog::accepted, this, [this, dialog] {
      if (dialog) exportProgram(dialog->request());
    });
    connect(dialog_, &QObject::destroyed, this, [this] { dialog_ = nullptr; });
    dialog_->open();
  });
  auto enable = [this, s] { export_->setEnabled(!s->lines().empty() || !s->paths().empty()); };
  connect(s, &Session::linesChanged, this, enable);
  connect(s, &Session::pathsChanged, this, enable);
  export_->setEnabled(false);
}

QList<ToolAction> PosesTool::actions() { return {{export_, MenuId::File, 32, -1}}; }

QList<ToolDock> PosesTool::docks() { return {{dock_, Qt::RightDockWidgetArea, "linesDock", {}, false}}; }

void PosesTool::activate() {
  dock_->show();
  dock_->raise();
}

std::vector<int> PosesTool::tableOrder() const {
  auto* main = qobject_cast<MainWindow*>(window());
  LinesPanel* lines = main ? main->linesPanel() : nullptr;
  if (!lines) return {};
  // The table's sort over every row: a proxy without the filter, sorted as the
  // table's is, so kept lines the filter hides keep their place too.
  QSortFilterProxyModel sorted;
  sorted.setSourceModel(lines->model());
  sorted.setSortRole(lines->filter()->sortRole());
  sorted.setSortCaseSensitivity(lines->filter()->sortCaseSensitivity());
  sorted.sort(lines->filter()->sortColumn(), lines->filter()->sortOrder());
  std::vector<int> uids;
  for (int row = 0; row < sorted.rowCount(); ++row)
    uids.push_back(sorted.index(row, 0).data(LinesModel::UidRole).toInt());
  return uids;
}

bool PosesTool::exportProgram(ProgramRequest request) {
  Session* s = workbench()->session();
  Notices* notices = workbench()->notices();
  request.order = tableOrder();
  try {
    const ProgramWritten w = writeProgramFile(*s, request);
    for (const auto& warning : w.warnings) notices->warning(QString::fromStdString(warning));
    notices->done(tr("Exported the robot program %1 (%2, frame: %3): %4")
                      .arg(request.path, poses::programFormatName(request.format), QString::fromStdString(w.frame),
                           QString::fromStdString(w.summary)));
    return true;
  } catch (const Error& e) {
    emit notices->error(tr("Cannot export the robot program"), QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace seamline::app
