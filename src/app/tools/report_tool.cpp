#include "app/tools/report_tool.h"

#include <QAction>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>

#include "app/jobs/notices.h"
#include "app/main_window.h"
#include "app/part_report.h"
#include "app/tools/torch_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/errors.h"

namespace seamline::app {

ReportTool::ReportTool(const ToolContext& context) : WorkbenchTool(context) {
  Session* s = workbench()->session();
  export_ = makeAction("actionExportReport", tr("Export &report..."), QString(), ":/icons/export.svg",
                       tr("Write the part's report (PDF or HTML): seams, fit-up, clearance, calibration, torch"));
  connect(export_, &QAction::triggered, this, [this, s] {
    const QString base =
        s->filePath().isEmpty() ? QString("report.pdf") : QFileInfo(s->filePath()).completeBaseName() + "-report.pdf";
    QString path =
        QFileDialog::getSaveFileName(window(), tr("Export report"), base, tr("PDF (*.pdf);;HTML (*.html *.htm)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += ".pdf";
    exportReport(path);
  });
  auto enable = [this, s] { export_->setEnabled(!s->lines().empty() || !s->paths().empty()); };
  connect(s, &Session::linesChanged, this, enable);
  connect(s, &Session::pathsChanged, this, enable);
  export_->setEnabled(false);
}

QList<ToolAction> ReportTool::actions() { return {{export_, MenuId::File, 33, -1}}; }

bool ReportTool::exportReport(const QString& path) {
  Notices* notices = workbench()->notices();
  auto* main = qobject_cast<MainWindow*>(window());
  TorchTool* torch = main ? main->tool<TorchTool>() : nullptr;
  ReportInput input;
  input.session = workbench()->session();
  input.torch = torch ? &torch->check() : nullptr;
  input.view = view()->grabView();
  input.created = QDateTime::currentDateTime().toString(Qt::ISODate);
  try {
    writeReport(input, path);
    notices->done(tr("Exported the report %1").arg(path));
    return true;
  } catch (const Error& e) {
    emit notices->error(tr("Cannot export the report"), QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace seamline::app
