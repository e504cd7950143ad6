#pragma once
// The document: the clouds, the configuration, the detection and the operator's
// decisions about its lines, the calibration, the camera. It is the single
// source of truth; panels and the view observe it through its signals, and
// every change an operator makes goes through its undo stack.
#include <QByteArray>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "app/weld_settings.h"
#include "calib/calibration_file.h"
#include "core/config.h"
#include "core/types.h"
#include "edit/line_edit.h"
#include "edit/line_set.h"
#include "edit/path_ops.h"

namespace seamline::edges {
struct EdgeResult;
}
namespace seamline::seam {
struct SeamResult;
}

namespace seamline::app {

struct CloudSource {
  QString path;  // absolute
  qint64 bytes = 0;
  QByteArray sha256;  // hex
  // The factor its coordinates were multiplied by on loading: 0.001 for a cloud
  // in millimetres the operator chose to open in metres, 1 for one in metres.
  double scale = 1;
};

struct CameraState {
  bool valid = false;
  std::array<double, 3> position{0, 0, 0}, focal_point{0, 0, 1}, view_up{0, -1, 0};
  double view_angle = 30;  // deg
};

// What one run replaces, as one undo step: the edge seams and the colour seam
// with the config that made them, and what the operator did to them.
struct Detection {
  Config config;
  std::shared_ptr<const edges::EdgeResult> result;  // null: nothing detected yet
  edit::LineSet lines;
  std::shared_ptr<const seam::SeamResult> seam;  // null: no colour seam extracted
  // The path seams, editable: the colour-seam paths (one per marker blob), then
  // the curved edge seams (app/seam_paths.h).
  std::vector<OrientedPath> paths;
};

// What replacing the clouds as an undo step swaps (a robot-pose capture added,
// captures merged): the clouds and everything that belongs to them.
struct CloudState {
  std::vector<CloudSource> sources;
  std::shared_ptr<const PointCloud> cloud;
  Detection detection;
  std::map<int, poses::SeamSettings> seam_welds;  // the per-seam weld settings of detection's lines
};

// The key to the session's undoable mutators: only the undo commands
// (commands/) can make one, so every change an operator makes goes through the
// undo stack, and nothing else can change the document behind its back.
class UndoAccess {
  UndoAccess() = default;
  friend class ReplaceDetectionCommand;
  friend class SetKeptCommand;
  friend class LineEditCommand;
  friend class PathEditCommand;
  friend class SetCalibrationCommand;
  friend class SetWeldSettingsCommand;
  friend class ReplaceCloudsCommand;
};

class Session : public QObject {
  Q_OBJECT
 public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  QUndoStack* undoStack() { return &undo_; }

  // The clouds, concatenated as detect-edges does. Replacing them starts a new
  // document: results, selection and undo history go.
  void setClouds(std::vector<CloudSource> sources, std::shared_ptr<const PointCloud> cloud);
  const std::vector<CloudSource>& sources() const { return sources_; }
  std::shared_ptr<const PointCloud> cloud() const { return cloud_; }
  bool hasCloud() const { return cloud_ != nullptr; }
  // Undo commands only: the clouds replaced within the document (its history
  // stays), with their detection and seam settings; the selection goes.
  CloudState cloudState() const;
  void restoreClouds(CloudState state, UndoAccess);

  const Config& config() const { return detection_.config; }
  std::shared_ptr<const edges::EdgeResult> result() const { return detection_.result; }
  const edit::LineSet& lines() const { return detection_.lines; }
  std::shared_ptr<const seam::SeamResult> seamResult() const { return detection_.seam; }
  const std::vector<OrientedPath>& paths() const { return detection_.paths; }
  const Detection& detection() const { return detection_; }

  // The state a document opens with (a session file, a recovery file, its
  // re-detection): not an undo step; the history starts after it.
  void openDetection(Detection detection);

  // Undo commands only: replaces config, result and lines at once.
  void setDetection(Detection detection, UndoAccess);
  // Undo commands only: the kept flag of one line.
  void setLineKept(int uid, bool kept, UndoAccess);
  // Undo commands only: an edit of the lines, and its exact undo.
  void applyLineEdit(const edit::LineEdit& edit, UndoAccess);
  void revertLineEdit(const edit::LineEdit& edit, UndoAccess);
  // Undo commands only: the paths after an edit (or its undo).
  void setPaths(std::vector<OrientedPath> paths, UndoAccess);
  // A preview while the operator drags (not in the undo history): the view draws
  // these lines instead of the session's until it is cleared.
  void setPreview(const std::optional<edit::LineSet>& lines);
  const std::optional<edit::LineSet>& preview() const { return preview_; }

  // Selected line uids in the order they were selected (not part of the undo history).
  const std::vector<int>& selection() const { return selection_; }
  void setSelection(std::vector<int> uids);
  // Selected path ids (the lines table's path rows), apart from the lines':
  // the line tools never see a path.
  const std::vector<int>& pathSelection() const { return path_selection_; }
  void setPathSelection(std::vector<int> ids);

  const std::optional<calib::CalibrationFile>& calibration() const { return calibration_; }
  // The cloud is in the robot base already (merged from robot poses): its seams
  // are exported as they are, labelled robot, with or without a calibration.
  bool cloudInRobotFrame() const { return cloud_ && cloud_->robot_frame; }
  // The transform of an export: identity for a cloud in the robot base, the
  // calibration's when `robot_frame` is asked, none (the sensor frame) otherwise
  // or when there is no calibration (the callers refuse that with a message).
  std::optional<SimilarityTransform> exportTransform(bool robot_frame) const;
  QString calibrationPath() const { return calibration_path_; }
  // The calibration a document opens with (not an undo step).
  void openCalibration(std::optional<calib::CalibrationFile> calibration, const QString& path);
  // Undo commands only: a calibration applied, loaded or cleared.
  void setCalibration(std::optional<calib::CalibrationFile> calibration, const QString& path, UndoAccess);

  // The torch and program settings (the Poses panel).
  const WeldSettings& weld() const { return weld_; }
  // The settings a document opens with (not an undo step).
  void openWeldSettings(WeldSettings weld);
  // Undo commands only.
  void setWeldSettings(WeldSettings weld, UndoAccess);

  const CameraState& camera() const { return camera_; }
  void setCamera(const CameraState& camera) { camera_ = camera; }

  // The session file; empty until saved or opened.
  QString filePath() const { return file_path_; }
  void setFilePath(const QString& path);
  // Unsaved changes: the undo stack is away from its clean state, or a change
  // outside it (cloud, calibration) happened since the last save.
  bool isModified() const;
  void markSaved();
  // Unsaved (a restored recovery file, say), whatever the undo stack says.
  void markModified() { setDirty(true); }
  // "name.seamline" or "untitled", with "*" when modified: for the title bar.
  QString displayName() const;

 signals:
  void cloudChanged();
  void detectionChanged();
  void linesChanged();
  void previewChanged();
  void pathsChanged();
  void selectionChanged();
  void pathSelectionChanged();
  void calibrationChanged();
  void weldChanged();
  void modifiedChanged(bool modified);
  void filePathChanged();

 private:
  void setDirty(bool dirty);
  void replaceDetection(Detection detection);
  void replaceClouds(CloudState state);
  void replaceCalibration(std::optional<calib::CalibrationFile> calibration, const QString& path);
  void prunePathSelection();

  QUndoStack undo_;
  std::vector<CloudSource> sources_;
  std::shared_ptr<const PointCloud> cloud_;
  Detection detection_;
  std::vector<int> selection_;
  std::vector<int> path_selection_;
  std::optional<edit::LineSet> preview_;
  std::optional<calib::CalibrationFile> calibration_;
  QString calibration_path_;
  WeldSettings weld_;
  CameraState camera_;
  QString file_path_;
  bool dirty_ = false;  // changed outside the undo stack since the last save
  bool last_modified_ = false;
};

}  // namespace seamline::app
