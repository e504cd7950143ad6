#include "app/jobs/hand_eye_jobs.h"

#include <QDir>
#include <QFileInfo>

#include <cmath>
#include <memory>

#include "app/commands/set_calibration_command.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/session.h"
#include "calib/hand_eye_io.h"
#include "core/errors.h"
#include "core/progress.h"

namespace seamline::app {

namespace {

QString failure(const JobOutcome& outcome) {
  return outcome.status == JobOutcome::Status::Failed ? outcome.error : QObject::tr("cancelled");
}

// The board views and pose pairs of `input`, as `handeye --images` finds them.
struct FoundBoards {
  std::vector<calib::BoardView> views;
  std::vector<calib::PosePair> pairs;
};

void findBoardsIn(const BoardImages& input, Progress& progress, FoundBoards& out) {
  if (input.folder.trimmed().isEmpty()) throw Error("choose the folder of the chessboard images");
  if (input.flange_poses.trimmed().isEmpty()) throw Error("choose the CSV of the flange poses, one per image");
  const std::string folder = input.folder.trimmed().toStdString();
  QString intrinsics = input.intrinsics.trimmed();
  if (intrinsics.isEmpty()) {
    intrinsics = QDir(input.folder.trimmed()).filePath("intrinsics.yaml");
    if (!QFileInfo::exists(intrinsics))
      throw Error(
          "no intrinsics for the colour camera: choose a YAML (fx, fy, cx, cy, width, height in px), "
          "or a recording folder, whose intrinsics.yaml is read");
  }
  const calib::Board board = calib::parseBoard(input.board.trimmed().toStdString());
  const calib::CameraIntrinsics k = calib::readIntrinsicsFile(intrinsics.toStdString());
  const std::vector<Eigen::Isometry3d> flange = calib::readFlangePosesCsv(input.flange_poses.trimmed().toStdString());
  const std::vector<std::string> images = calib::listImages(folder);
  if (images.size() != flange.size())
    throw Error(std::to_string(images.size()) + " images but " + std::to_string(flange.size()) +
                " flange poses: give one pose per image, in the images' order");
  out.views = calib::detectBoards(images, board, k, &progress);
  out.pairs = calib::pairsFromViews(out.views, flange);
}

SimilarityTransform similarityOf(const Eigen::Isometry3d& pose) {
  SimilarityTransform t;
  t.rotation = pose.linear();
  t.translation = pose.translation();
  return t;
}
}  // namespace

HandEyeJobs::HandEyeJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent)
    : QObject(parent), session_(session), gate_(gate), notices_(notices) {}

void HandEyeJobs::compute(const std::vector<calib::PosePair>& pairs, const calib::HandEyeOptions& options) {
  if (gate_->busy()) {
    emit computed(false, tr("Wait for \"%1\" to finish, or cancel it.").arg(gate_->title()));
    return;
  }
  auto result = std::make_shared<calib::HandEyeResult>();
  gate_->start(
      JobKind::HandEye, tr("Compute the hand-eye calibration"),
      [pairs, options, result](Progress& progress) { *result = calib::calibrateHandEye(pairs, options, &progress); },
      [this, result, n = pairs.size()](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          emit notices_->logMessage(LogLevel::Error, tr("Hand-eye calibration: %1").arg(failure(outcome)));
          emit computed(false, failure(outcome));
          return;
        }
        result_ = *result;
        notices_->info(tr("Hand-eye calibration (%1, %2) from %3 poses: rms %4 deg, %5 mm")
                           .arg(qs(calib::setupName(result->setup)), qs(calib::methodName(result->method)))
                           .arg(n)
                           .arg(result->rms_rotation_deg, 0, 'f', 3)
                           .arg(result->rms_translation * 1000, 0, 'f', 3));
        for (const auto& w : result->warnings) notices_->warning(tr("Hand-eye: %1").arg(qs(w)));
        emit computed(true, QString());
      });
}

void HandEyeJobs::findBoards(const BoardImages& input) {
  if (gate_->busy()) {
    emit boardsFound(false, tr("Wait for \"%1\" to finish, or cancel it.").arg(gate_->title()));
    return;
  }
  auto found = std::make_shared<FoundBoards>();
  gate_->start(
      JobKind::HandEye, tr("Find the chessboards"),
      [input, found](Progress& progress) { findBoardsIn(input, progress, *found); },
      [this, found](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          emit notices_->logMessage(LogLevel::Error, tr("Find the chessboards: %1").arg(failure(outcome)));
          emit boardsFound(false, failure(outcome));
          return;
        }
        views_ = std::move(found->views);
        found_pairs_ = std::move(found->pairs);
        for (const auto& v : views_)
          if (!v.found) notices_->warning(tr("Hand-eye: '%1' left out: %2").arg(qs(v.image), qs(v.reason)));
        notices_->info(tr("Hand-eye: %1 pose pairs from %2 images").arg(found_pairs_.size()).arg(views_.size()));
        emit boardsFound(true, QString());
      });
}

calib::CalibrationFile HandEyeJobs::sessionCalibration(const calib::HandEyeResult& result,
                                                       const std::optional<Eigen::Isometry3d>& flange) {
  calib::CalibrationFile c;
  c.rms = result.rms_translation;
  c.warnings = result.warnings;
  if (result.setup == calib::HandEyeSetup::EyeToHand) {
    c.transform = similarityOf(result.hand_eye);
    c.kind = "eye_to_hand";
    return c;
  }
  if (!flange)
    throw Error(
        "an eye-in-hand calibration maps the camera into the flange: give the flange pose the session's "
        "cloud was captured from (x, y, z in m, then the quaternion w, x, y, z)");
  c.transform = similarityOf(*flange * result.hand_eye);
  return c;
}

bool HandEyeJobs::apply(const calib::HandEyeResult& result, const std::optional<Eigen::Isometry3d>& flange,
                        const QString& source) {
  calib::CalibrationFile c;
  try {
    c = sessionCalibration(result, flange);
  } catch (const Error& e) {
    emit notices_->error(tr("Cannot apply the hand-eye calibration"), qs(e.what()));
    return false;
  }
  session_->undoStack()->push(
      new SetCalibrationCommand(session_, c, source.isEmpty() ? QString() : QFileInfo(source).absoluteFilePath(),
                                tr("Apply the hand-eye calibration (%1)").arg(qs(calib::setupName(result.setup)))));
  notices_->info(tr("Hand-eye calibration applied to the session (rms %1 mm): exports can use the robot frame")
                     .arg(c.rms * 1000, 0, 'f', 3));
  return true;
}

}  // namespace seamline::app
