#include "app/session.h"

#include <QFileInfo>

#include <algorithm>

#include "edges/edge_types.h"

namespace seamline::app {

Session::Session(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { setDirty(dirty_); });
}

Session::~Session() = default;

void Session::setClouds(std::vector<CloudSource> sources, std::shared_ptr<const PointCloud> cloud) {
  CloudState state{std::move(sources), std::move(cloud), Detection{}, {}};
  // The parameters stay, the results belong to the old cloud; so do the seams'
  // own weld settings (the defaults stay, as the parameters do).
  state.detection.config = detection_.config;
  undo_.clear();
  replaceClouds(std::move(state));
  setDirty(true);
}

std::optional<SimilarityTransform> Session::exportTransform(bool robot_frame) const {
  if (cloudInRobotFrame()) return SimilarityTransform{};
  if (robot_frame && calibration_) return calibration_->transform;
  return std::nullopt;
}

CloudState Session::cloudState() const { return {sources_, cloud_, detection_, weld_.seams}; }

void Session::restoreClouds(CloudState state, UndoAccess) { replaceClouds(std::move(state)); }

void Session::replaceClouds(CloudState state) {
  sources_ = std::move(state.sources);
  cloud_ = std::move(state.cloud);
  detection_ = std::move(state.detection);
  weld_.seams = std::move(state.seam_welds);
  selection_.clear();
  emit cloudChanged();
  emit detectionChanged();
  emit linesChanged();
  emit pathsChanged();
  emit selectionChanged();
  prunePathSelection();
  emit weldChanged();
}

void Session::openDetection(Detection detection) { replaceDetection(std::move(detection)); }

void Session::setDetection(Detection detection, UndoAccess) { replaceDetection(std::move(detection)); }

void Session::replaceDetection(Detection detection) {
  detection_ = std::move(detection);
  // Keep the selection on the seams that are still there.
  const auto gone = [this](int uid) { return detection_.lines.find(uid) == nullptr; };
  const std::size_t before = selection_.size();
  selection_.erase(std::remove_if(selection_.begin(), selection_.end(), gone), selection_.end());
  emit detectionChanged();
  emit linesChanged();
  emit pathsChanged();
  if (selection_.size() != before) emit selectionChanged();
  prunePathSelection();
}

void Session::setPaths(std::vector<OrientedPath> paths, UndoAccess) {
  detection_.paths = std::move(paths);
  emit pathsChanged();
  prunePathSelection();
}

void Session::prunePathSelection() {
  std::vector<int> still;
  for (int id : path_selection_)
    if (std::any_of(detection_.paths.begin(), detection_.paths.end(),
                    [id](const OrientedPath& p) { return p.id == id; }))
      still.push_back(id);
  setPathSelection(still);
}

void Session::setPathSelection(std::vector<int> ids) {
  std::vector<int> unique;
  for (int id : ids)
    if (std::find(unique.begin(), unique.end(), id) == unique.end()) unique.push_back(id);
  if (unique == path_selection_) return;
  path_selection_ = std::move(unique);
  emit pathSelectionChanged();
}

void Session::setLineKept(int uid, bool kept, UndoAccess) {
  if (detection_.lines.setKept(uid, kept)) emit linesChanged();
}

void Session::applyLineEdit(const edit::LineEdit& edit, UndoAccess) {
  edit.apply(detection_.lines);
  emit linesChanged();
  setSelection(edit.result());
}

void Session::revertLineEdit(const edit::LineEdit& edit, UndoAccess) {
  edit.revert(detection_.lines);
  emit linesChanged();
  std::vector<int> still;
  for (int uid : selection_)
    if (detection_.lines.find(uid)) still.push_back(uid);
  setSelection(still);
}

void Session::setPreview(const std::optional<edit::LineSet>& lines) {
  preview_ = lines;
  emit previewChanged();
}

void Session::setSelection(std::vector<int> uids) {
  // The order of selection is kept: "Trim to" trims the first selected line to
  // the second, and the inspector shows the first. A repeated uid keeps its first place.
  std::vector<int> unique;
  for (int uid : uids)
    if (std::find(unique.begin(), unique.end(), uid) == unique.end()) unique.push_back(uid);
  uids = std::move(unique);
  if (uids == selection_) return;
  selection_ = std::move(uids);
  emit selectionChanged();
}

void Session::openCalibration(std::optional<calib::CalibrationFile> calibration, const QString& path) {
  replaceCalibration(std::move(calibration), path);
}

void Session::setCalibration(std::optional<calib::CalibrationFile> calibration, const QString& path, UndoAccess) {
  replaceCalibration(std::move(calibration), path);
}

void Session::replaceCalibration(std::optional<calib::CalibrationFile> calibration, const QString& path) {
  calibration_ = std::move(calibration);
  calibration_path_ = calibration_ ? path : QString();
  emit calibrationChanged();
}

void Session::openWeldSettings(WeldSettings weld) {
  weld_ = std::move(weld);
  emit weldChanged();
}

void Session::setWeldSettings(WeldSettings weld, UndoAccess) {
  weld_ = std::move(weld);
  emit weldChanged();
}

void Session::setFilePath(const QString& path) {
  file_path_ = path;
  emit filePathChanged();
}

bool Session::isModified() const { return dirty_ || !undo_.isClean(); }

void Session::markSaved() {
  undo_.setClean();
  setDirty(false);
}

QString Session::displayName() const {
  const QString name = file_path_.isEmpty() ? tr("untitled") : QFileInfo(file_path_).fileName();
  return isModified() ? name + "*" : name;
}

void Session::setDirty(bool dirty) {
  dirty_ = dirty;
  const bool modified = isModified();
  if (modified != last_modified_) {
    last_modified_ = modified;
    emit modifiedChanged(modified);
  }
}

}  // namespace seamline::app
