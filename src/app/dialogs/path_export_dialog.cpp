#include "app/dialogs/path_export_dialog.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>

#include "app/seam_paths.h"
#include "app/session.h"
#include "ui_path_export_dialog.h"

namespace seamline::app {

namespace {
const char* kLastPathFolder = "export/lastFolder";
}

PathExportDialog::PathExportDialog(const Session& session, QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::PathExportDialog>()) {
  ui_->setupUi(this);
  int kept = 0, curves = 0;
  double length = 0;
  std::size_t samples = 0;
  for (const auto& p : session.paths()) {
    if (!p.kept) continue;
    ++kept;
    curves += isCurve(p);
    length += pathLength(p.points);
    samples += p.points.size();
  }
  const bool oneColourPath = kept == 1 && curves == 0;
  ui_->summary->setText(kept == 0 ? tr("No path is kept: check Keep for a path in the lines table.")
                                  : tr("%n kept path(s): %1 mm in %2 samples, written as a %3 file.", nullptr, kept)
                                        .arg(length * 1000, 0, 'f', 1)
                                        .arg(samples)
                                        .arg(oneColourPath ? tr("path (v1, one seam)") : tr("paths (v1)")));
  const bool calibrated = session.calibration().has_value();
  ui_->robotFrame->setEnabled(calibrated);
  ui_->calibrationNote->setText(calibrated ? tr("Calibration: %1").arg(session.calibrationPath())
                                           : tr("No calibration is loaded (Tools > Calibration, or File > Load "
                                                "calibration): the robot frame is not available."));
  if (session.cloudInRobotFrame()) {
    ui_->robotFrame->setEnabled(true);
    ui_->calibrationNote->setText(
        tr("The cloud is in the robot base (merged from robot poses): exported in the robot frame as it is."));
  }
  if (calibrated || session.cloudInRobotFrame()) ui_->robotFrame->setChecked(true);
  const QString folder = QSettings().value(kLastPathFolder, QDir::homePath()).toString();
  const QString base =
      session.filePath().isEmpty()
          ? (session.sources().empty() ? QString("seam") : QFileInfo(session.sources().front().path).completeBaseName())
          : QFileInfo(session.filePath()).completeBaseName();
  ui_->path->setText(QDir(folder).filePath(base + (oneColourPath ? "-path.txt" : "-paths.txt")));
  connect(ui_->browse, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export the paths"), ui_->path->text(),
                                                      tr("Path files (*.txt);;All files (*)"));
    if (!file.isEmpty()) ui_->path->setText(file);
  });
  connect(ui_->buttons, &QDialogButtonBox::accepted, this, &PathExportDialog::accept);
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &PathExportDialog::reject);
}

PathExportDialog::~PathExportDialog() = default;

QString PathExportDialog::path() const { return ui_->path->text().trimmed(); }
bool PathExportDialog::robotFrame() const { return ui_->robotFrame->isChecked() && ui_->robotFrame->isEnabled(); }
void PathExportDialog::setPath(const QString& path) { ui_->path->setText(path); }
void PathExportDialog::setRobotFrame(bool robot) { (robot ? ui_->robotFrame : ui_->sensorFrame)->setChecked(true); }

void PathExportDialog::accept() {
  if (path().isEmpty()) {
    ui_->path->setFocus();
    ui_->path->setPlaceholderText(tr("a file name is needed"));
    return;
  }
  QSettings().setValue(kLastPathFolder, QFileInfo(path()).absolutePath());
  QDialog::accept();
}

}  // namespace seamline::app
