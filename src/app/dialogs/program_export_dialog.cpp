#include "app/dialogs/program_export_dialog.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>

#include "app/session.h"
#include "ui_program_export_dialog.h"

namespace seamline::app {

namespace {

const char* kLastProgramFolder = "exportProgram/lastFolder";

struct FormatEntry {
  poses::ProgramFormat format;
  const char* label;
  const char* extension;
};
const FormatEntry kFormats[] = {{poses::ProgramFormat::rapid, "ABB RAPID module (.mod)", ".mod"},
                                {poses::ProgramFormat::urscript, "Universal Robots URScript (.script)", ".script"},
                                {poses::ProgramFormat::csv, "CSV of poses (.csv)", ".csv"},
                                {poses::ProgramFormat::poses, "Seamline poses file (.txt)", ".txt"}};

const FormatEntry& entryOf(poses::ProgramFormat format) {
  for (const auto& e : kFormats)
    if (e.format == format) return e;
  return kFormats[0];
}

QString withExtension(const QString& path, const char* extension) {
  const QFileInfo f(path);
  const QString base = f.completeBaseName().isEmpty() ? QString("program") : f.completeBaseName();
  return QDir(f.path()).filePath(base + extension);
}

}  // namespace

ProgramExportDialog::ProgramExportDialog(const Session& session, QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::ProgramExportDialog>()) {
  ui_->setupUi(this);
  for (const auto& e : kFormats) ui_->format->addItem(tr(e.label), static_cast<int>(e.format));
  int kept = 0;
  for (const auto& l : session.lines().lines()) kept += l.kept;
  int paths = 0;
  for (const auto& p : session.paths()) paths += p.kept;
  ui_->summary->setText(
      paths == 0 ? tr("%n kept seam(s), in the lines table's order.", nullptr, kept)
                 : tr("%1 kept line(s), in the lines table's order, then %2 kept path(s).").arg(kept).arg(paths));
  calibrated_ = session.calibration().has_value();
  ui_->calibrationNote->setText(
      calibrated_
          ? tr("Calibration: %1")
                .arg(session.calibrationPath().isEmpty() ? tr("computed in this session") : session.calibrationPath())
          : tr("No calibration is applied in this session: the robot frame is not "
               "available (File > Load calibration)."));
  if (session.cloudInRobotFrame()) {
    calibrated_ = true;  // nothing to map: the robot frame is the cloud's
    ui_->calibrationNote->setText(
        tr("The cloud is in the robot base (merged from robot poses): exported in the robot frame as it is."));
  }
  if (calibrated_) ui_->robotFrame->setChecked(true);
  const QString folder = QSettings().value(kLastProgramFolder, QDir::homePath()).toString();
  const QString base = session.filePath().isEmpty()
                           ? (session.sources().empty() ? QString("program")
                                                        : QFileInfo(session.sources().front().path).completeBaseName())
                           : QFileInfo(session.filePath()).completeBaseName();
  ui_->path->setText(QDir(folder).filePath(base + "-program.mod"));
  connect(ui_->format, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { ui_->path->setText(withExtension(ui_->path->text().trimmed(), entryOf(format()).extension)); });
  connect(ui_->browse, &QPushButton::clicked, this, [this] {
    const FormatEntry& e = entryOf(format());
    const QString file = QFileDialog::getSaveFileName(this, tr("Export robot program"), ui_->path->text(),
                                                      tr(e.label) + QString(";;") + tr("All files (*)"));
    if (!file.isEmpty()) ui_->path->setText(file);
  });
  connect(ui_->buttons, &QDialogButtonBox::accepted, this, &ProgramExportDialog::accept);
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &ProgramExportDialog::reject);
}

ProgramExportDialog::~ProgramExportDialog() = default;

poses::ProgramFormat ProgramExportDialog::format() const {
  return static_cast<poses::ProgramFormat>(ui_->format->currentData().toInt());
}

ProgramRequest ProgramExportDialog::request() const {
  ProgramRequest r;
  r.path = ui_->path->text().trimmed();
  r.format = format();
  r.robot_frame = ui_->robotFrame->isChecked();
  return r;
}

void ProgramExportDialog::setPath(const QString& path) { ui_->path->setText(path); }

void ProgramExportDialog::setFormat(poses::ProgramFormat f) {
  ui_->format->setCurrentIndex(ui_->format->findData(static_cast<int>(f)));
}

void ProgramExportDialog::setRobotFrame(bool robot) { (robot ? ui_->robotFrame : ui_->sensorFrame)->setChecked(true); }

QString ProgramExportDialog::refusal() const { return ui_->refusal->text(); }

void ProgramExportDialog::accept() {
  ui_->refusal->clear();
  if (ui_->path->text().trimmed().isEmpty()) {
    ui_->refusal->setText(tr("A file name is needed."));
    ui_->path->setFocus();
    return;
  }
  if (ui_->robotFrame->isChecked() && !calibrated_) {
    ui_->refusal->setText(
        tr("The robot frame needs a calibration, and none is applied in this session. Load or "
           "compute one first (File > Load calibration), or export in the sensor frame."));
    return;
  }
  QSettings().setValue(kLastProgramFolder, QFileInfo(ui_->path->text().trimmed()).absolutePath());
  QDialog::accept();
}

}  // namespace seamline::app
