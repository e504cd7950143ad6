#include "app/jobs/calibration_jobs.h"

#include <QFileInfo>

#include "app/commands/set_calibration_command.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/session.h"
#include "core/errors.h"

namespace seamline::app {

CalibrationJobs::CalibrationJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent)
    : QObject(parent), session_(session), gate_(gate), notices_(notices) {}

bool CalibrationJobs::load(const QString& path) {
  calib::CalibrationFile c;
  try {
    c = calib::readCalibrationFile(path.toStdString());
  } catch (const Error& e) {
    emit notices_->logMessage(LogLevel::Error, tr("Load calibration failed: %1").arg(qs(e.what())));
    emit notices_->error(tr("Cannot load the calibration"), qs(e.what()));
    return false;
  }
  session_->undoStack()->push(new SetCalibrationCommand(session_, c, QFileInfo(path).absoluteFilePath(),
                                                        tr("Load the calibration %1").arg(QFileInfo(path).fileName())));
  notices_->info(tr("Calibration %1 loaded (rms %2 mm, scale %3): exports can use the robot frame")
                     .arg(path)
                     .arg(c.rms * 1000, 0, 'f', 2)
                     .arg(c.transform.scale, 0, 'g', 6));
  for (const auto& w : c.warnings) notices_->warning(qs(w));
  return true;
}

void CalibrationJobs::compute(const std::vector<calib::PointPair>& pairs, const calib::CalibrationOptions& options) {
  if (gate_->busy()) {
    emit computed(false, tr("Wait for \"%1\" to finish, or cancel it.").arg(gate_->title()));
    return;
  }
  auto result = std::make_shared<calib::CalibrationFile>();
  gate_->start(
      JobKind::Calibration, tr("Compute the calibration"),
      [pairs, options, result](Progress&) { *result = calib::calibrate(pairs, options); },
      [this, result, n = pairs.size(), scale = options.estimate_scale](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          const QString why = outcome.status == JobOutcome::Status::Failed ? outcome.error : tr("cancelled");
          emit notices_->logMessage(LogLevel::Error, tr("Calibration: %1").arg(why));
          emit computed(false, why);
          return;
        }
        computed_ = *result;
        notices_->info(tr("Calibration from %1 pairs (%2): rms %3 mm, scale %4")
                           .arg(n)
                           .arg(scale ? tr("with scale") : tr("rigid"))
                           .arg(result->rms * 1000, 0, 'f', 3)
                           .arg(result->transform.scale, 0, 'g', 8));
        for (const auto& w : result->warnings) notices_->warning(tr("Calibration: %1").arg(qs(w)));
        emit computed(true, QString());
      });
}

void CalibrationJobs::apply(const calib::CalibrationFile& calibration, const QString& source) {
  session_->undoStack()->push(new SetCalibrationCommand(
      session_, calibration, source.isEmpty() ? QString() : QFileInfo(source).absoluteFilePath(),
      tr("Apply the calibration (rms %1 mm)").arg(calibration.rms * 1000, 0, 'f', 3)));
  notices_->info(tr("Calibration applied to the session (rms %1 mm): exports can use the robot frame")
                     .arg(calibration.rms * 1000, 0, 'f', 3));
}

void CalibrationJobs::clear() {
  if (!session_->calibration()) return;
  session_->undoStack()->push(
      new SetCalibrationCommand(session_, std::nullopt, QString(), tr("Clear the calibration")));
}

}  // namespace seamline::app
