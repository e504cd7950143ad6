#pragma once
// The capture dialog's robot poses (a camera on the flange): each grab taken at
// a flange pose (typed, or the next of an imported CSV) joins the ones before
// it in the robot base, base = flange * hand_eye * camera, and the session's
// cloud becomes all of them side by side, each capture in its own colour (View >
// Colour by capture), one undo step per grab; Merge aligns them by ICP over
// their overlap (registration::mergeViews, as `seamline-cli merge --refine`)
// into one cloud in the robot frame, one more undo step. Each state is written
// as a PCD beside the grabs, so the session file and recovery keep it.
#include <QGroupBox>

#include <Eigen/Geometry>

#include <deque>
#include <map>
#include <optional>
#include <vector>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace seamline::app {

class JobGate;
class Workbench;

struct PoseGrab {
  QString path;  // the grab's cloud, in the camera frame
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();
  std::size_t points = 0;
};

class RobotPoseGrabs : public QGroupBox {
  Q_OBJECT
 public:
  // The merges run on `jobs` (the capture dialog's own gate).
  RobotPoseGrabs(Workbench* workbench, JobGate* jobs, QWidget* parent = nullptr);

  // Checked: a grab joins the robot poses instead of opening as a new cloud.
  bool active() const { return isChecked(); }
  void setHandEyeFile(const QString& path);
  // The next grab's flange pose, "x,y,z,qw,qx,qy,qz" (m, unit quaternion).
  void setNextFlange(const QString& row);
  // The next grabs' flange poses, in order (the CSV of `merge --flange-poses`).
  bool importFlangePoses(const QString& path);
  int queuedPoses() const { return static_cast<int>(queue_.size()); }

  // The grab written to `path` joins the others at the next flange pose;
  // finished() tells how it went (the reason when the pose or hand-eye is missing).
  void addGrab(const QString& path);
  // All grabs merged, aligned by ICP when Refine is checked.
  void merge();
  void setRefine(bool on);
  // The grabs of the session's present cloud (none when it is not theirs).
  std::vector<PoseGrab> grabs() const;
  QString message() const;

 signals:
  void finished(bool ok, const QString& message);
  // The session's cloud is captures side by side (true) or merged (false).
  void showCaptures(bool side_by_side);

 private:
  void buildWidgets();
  void run(std::vector<PoseGrab> grabs, bool refine, const QString& what);
  void sessionChanged();
  void report(bool ok, const QString& text);
  std::optional<Eigen::Isometry3d> nextFlange(QString* why);
  std::optional<Eigen::Isometry3d> handEye(QString* why) const;

  Workbench* workbench_;
  JobGate* jobs_;
  QLineEdit *hand_eye_ = nullptr, *flange_ = nullptr;
  QLabel *queued_ = nullptr, *message_ = nullptr;
  QTableWidget* table_ = nullptr;
  QCheckBox* refine_ = nullptr;
  QPushButton* merge_ = nullptr;
  std::deque<Eigen::Isometry3d> queue_;
  struct State {
    std::vector<PoseGrab> grabs;
    bool merged = false;
  };
  std::map<QString, State> states_;  // a written state's PCD -> its grabs
};

}  // namespace seamline::app
