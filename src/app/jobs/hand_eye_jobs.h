#pragma once
// Hand-eye calibration in the workbench (eye-in-hand: the camera on the flange;
// eye-to-hand: a fixed camera): the boards found in a folder of images and the
// hand-eye transform computed off the UI thread, through the workbench's job
// gate, with the engine's functions the CLI's `handeye` calls; the result
// applied to the session as its sensor-to-robot calibration, one undo step.
#include <QObject>
#include <QString>

#include <Eigen/Geometry>

#include <optional>
#include <vector>

#include "calib/board_detection.h"
#include "calib/calibration_file.h"
#include "calib/hand_eye.h"

namespace seamline::app {

class JobGate;
class Notices;
class Session;

// What `handeye --images` takes: the images, the flange pose of each, the board
// and the colour camera's intrinsics (empty: the folder's intrinsics.yaml, as a
// recording has).
struct BoardImages {
  QString folder;
  QString flange_poses;  // CSV, one row per image in the images' order
  QString board = "9x6:0.025";
  QString intrinsics;
};

class HandEyeJobs : public QObject {
  Q_OBJECT
 public:
  HandEyeJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent = nullptr);

  // The hand-eye transform of `pairs`; the result (or the reason) with computed().
  void compute(const std::vector<calib::PosePair>& pairs, const calib::HandEyeOptions& options);
  const std::optional<calib::HandEyeResult>& lastResult() const { return result_; }
  // The boards of a folder of images and their pose pairs; boardsFound() tells.
  void findBoards(const BoardImages& input);
  const std::vector<calib::BoardView>& lastViews() const { return views_; }
  const std::vector<calib::PosePair>& lastPairs() const { return found_pairs_; }

  // The session's sensor-to-robot calibration from a hand-eye result: eye-to-hand
  // the fixed camera in the base; eye-in-hand the camera at `flange` (the pose
  // the session's cloud was captured from), robot = flange * hand_eye * camera.
  // Throws Error for eye-in-hand without a flange pose.
  static calib::CalibrationFile sessionCalibration(const calib::HandEyeResult& result,
                                                   const std::optional<Eigen::Isometry3d>& flange);
  // Undoable; false (the reason shown) when it cannot be applied.
  bool apply(const calib::HandEyeResult& result, const std::optional<Eigen::Isometry3d>& flange, const QString& source);

 signals:
  void computed(bool ok, const QString& why);
  void boardsFound(bool ok, const QString& why);

 private:
  Session* session_;
  JobGate* gate_;
  Notices* notices_;
  std::optional<calib::HandEyeResult> result_;
  std::vector<calib::BoardView> views_;
  std::vector<calib::PosePair> found_pairs_;
};

}  // namespace seamline::app
