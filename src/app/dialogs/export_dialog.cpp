#include "app/dialogs/export_dialog.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>

#include "ui_export_dialog.h"

namespace seamline::app {

namespace {
const char* kLastFolder = "export/lastFolder";
}

ExportDialog::ExportDialog(const Session& session, QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::ExportDialog>()) {
  ui_->setupUi(this);
  int kept = 0, concave = 0;
  for (const auto& l : session.lines().lines()) {
    kept += l.kept;
    concave += l.concave;
  }
  const int selected = static_cast<int>(session.selection().size());
  ui_->kept->setText(tr("Kept lines (%1)").arg(kept));
  ui_->concave->setText(tr("Concave lines, the weld candidates (%1)").arg(concave));
  ui_->selected->setText(tr("Selected lines (%1)").arg(selected));
  ui_->all->setText(tr("All lines (%1)").arg(session.lines().size()));
  ui_->selected->setEnabled(selected > 0);
  const bool calibrated = session.calibration().has_value();
  ui_->robotFrame->setEnabled(calibrated);
  ui_->calibrationNote->setText(calibrated ? tr("Calibration: %1").arg(session.calibrationPath())
                                           : tr("No calibration is loaded (File > Load calibration): the robot frame "
                                                "is not available."));
  if (session.cloudInRobotFrame()) {
    ui_->robotFrame->setEnabled(true);
    ui_->calibrationNote->setText(
        tr("The cloud is in the robot base (merged from robot poses): exported in the robot frame as it is."));
  }
  if (calibrated || session.cloudInRobotFrame()) ui_->robotFrame->setChecked(true);
  const QString folder = QSettings().value(kLastFolder, QDir::homePath()).toString();
  const QString base = session.filePath().isEmpty()
                           ? (session.sources().empty() ? QString("lines")
                                                        : QFileInfo(session.sources().front().path).completeBaseName())
                           : QFileInfo(session.filePath()).completeBaseName();
  ui_->path->setText(QDir(folder).filePath(base + "-lines.txt"));
  connect(ui_->browse, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export lines"), ui_->path->text(),
                                                      tr("Lines files (*.txt);;All files (*)"));
    if (!file.isEmpty()) ui_->path->setText(file);
  });
  connect(ui_->buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
}

ExportDialog::~ExportDialog() = default;

ExportRequest ExportDialog::request() const {
  ExportRequest r;
  r.path = ui_->path->text().trimmed();
  r.choice = ui_->concave->isChecked()    ? edit::LineChoice::Concave
             : ui_->selected->isChecked() ? edit::LineChoice::Selected
             : ui_->all->isChecked()      ? edit::LineChoice::All
                                          : edit::LineChoice::Kept;
  r.robot_frame = ui_->robotFrame->isChecked() && ui_->robotFrame->isEnabled();
  return r;
}

void ExportDialog::setPath(const QString& path) { ui_->path->setText(path); }

void ExportDialog::setChoice(edit::LineChoice choice) {
  switch (choice) {
    case edit::LineChoice::Kept: ui_->kept->setChecked(true); break;
    case edit::LineChoice::Concave: ui_->concave->setChecked(true); break;
    case edit::LineChoice::Selected: ui_->selected->setChecked(true); break;
    case edit::LineChoice::All: ui_->all->setChecked(true); break;
  }
}

void ExportDialog::setRobotFrame(bool robot) { (robot ? ui_->robotFrame : ui_->sensorFrame)->setChecked(true); }

void ExportDialog::accept() {
  if (ui_->path->text().trimmed().isEmpty()) {
    ui_->path->setFocus();
    ui_->path->setPlaceholderText(tr("a file name is needed"));
    return;
  }
  QSettings().setValue(kLastFolder, QFileInfo(ui_->path->text().trimmed()).absolutePath());
  QDialog::accept();
}

}  // namespace seamline::app
