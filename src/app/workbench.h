#pragma once
// What the operator asks for, done: open clouds and sessions, detect seams,
// re-run after a parameter change, export, save. Every engine call runs as a
// job off the UI thread; results land in the session as undoable steps. The
// window (main_window.h) only wires actions to these slots, and the tests
// drive the same slots through the real actions.
#include <QObject>
#include <QStringList>
#include <QTimer>

#include <functional>
#include <optional>

#include "app/jobs.h"
#include "app/session.h"
#include "calib/horn.h"
#include "edit/line_set.h"

namespace seamline::app {

enum class LogLevel { Info, Warning, Error };

struct ExportRequest {
  QString path;
  edit::LineChoice choice = edit::LineChoice::Kept;
  bool robot_frame = false;  // needs a calibration
};

class Workbench : public QObject {
  Q_OBJECT
 public:
  explicit Workbench(QObject* parent = nullptr);
  ~Workbench() override;

  Session* session() { return &session_; }
  JobRunner* jobs() { return &jobs_; }
  // Pause after the last parameter change before the re-run starts.
  void setRerunDelay(int ms) { rerun_timer_.setInterval(ms); }
  // Engine time of the last detection or re-run (only the stages that ran).
  double lastEngineMs() const { return last_engine_ms_; }
  // What the parameters panel shows: the change waiting for its re-run, or the
  // session's config.
  const Config& displayedConfig() const { return pending_config_ ? *pending_config_ : session_.config(); }
  // The points a pass-through would keep (1 per cloud point) and how many: for the
  // box's live preview (a pass over the cloud: milliseconds, on the UI thread).
  std::vector<std::uint8_t> previewPassThrough(const PassThroughParams& params, std::size_t* kept) const;
  // The change now, without the pause of a parameter edit (the pass-through box's Apply).
  void applyConfigNow(const Config& config);

  // The session as its file holds it (for Save and the autosave).
  struct SessionData sessionData() const;
  // A session opened from a recovery file: the path of the session it was
  // autosaved from (empty for an unsaved one).
  QString openedOriginalPath() const { return opened_original_path_; }

  // The colour mask of `params` over the cloud (1 per point) and its count: for
  // the colour tool's live view (a pass over the cloud, on the UI thread).
  std::vector<std::uint8_t> previewColourMask(const SeamParams& params, std::size_t* marked) const;
  // Undoable: an edit of the colour-seam paths (delete, trim, reverse).
  bool applyPathEdit(const std::function<std::vector<OrientedPath>(const std::vector<OrientedPath>&)>& tool,
                     const QString& text);

  // The calibration of `pairs` (Horn's method), off the UI thread; the result
  // (or the reason) comes with calibrationComputed.
  void computeCalibration(const std::vector<calib::PointPair>& pairs, const calib::CalibrationOptions& options);
  const std::optional<calib::CalibrationFile>& computedCalibration() const { return computed_calibration_; }
  // The calibration becomes the session's: exports and the robot axes use it.
  // `source`: the file it was saved to or loaded from (may be empty).
  void applyCalibration(const calib::CalibrationFile& calibration, const QString& source);

  // A parameter change waits for its re-run.
  bool hasPendingConfig() const { return pending_config_.has_value(); }

  // Undoable: an edit of the lines built from the current ones (a tool of
  // edit/line_ops.h). False, with the reason in the status and the log, when the
  // tool does not apply. (Not a slot: moc cannot read the std::function.)
  bool applyEdit(const std::function<edit::LineEdit(const edit::LineSet&)>& tool);

 public slots:
  // Loads and concatenates the clouds (PCD, PLY, XYZ). On success they replace
  // the document; on failure the session is unchanged and error() is emitted.
  void openClouds(const QStringList& paths);
  // A .seamline file: clouds, config, calibration, camera; re-detects when the
  // session had a detection and restores the kept flags of its lines.
  // `recovery`: a recovery file; the session then stands for the file it was
  // autosaved from (or an unsaved one) and is marked unsaved.
  void openSession(const QString& path, bool recovery = false);
  // True when written.
  bool saveSession(const QString& path);
  void detect();
  // The parameters panel's config: after a pause, re-run from the first stage it
  // affects (or just take it, when nothing was detected yet).
  void requestConfig(const Config& config);
  void cancel();
  bool exportLines(const ExportRequest& request);
  bool loadCalibration(const QString& path);
  // The colour seam of the cloud with `params` (off the UI thread; re-run from the
  // stage the change affects); its path replaces the previous one, as one undo step.
  void extractSeam(const SeamParams& params);
  // The path file v1 of the colour-seam path, in the sensor or the robot frame.
  bool exportPath(const QString& path, bool robot_frame);
  void clearCalibration();
  // Undoable: the kept flag of lines.
  void setKept(const std::vector<int>& uids, bool kept);
  bool loadConfigFile(const QString& path);
  bool saveConfigFile(const QString& path);
  void resetConfig();

 signals:
  void logMessage(seamline::app::LogLevel level, const QString& text);
  // A failure the operator must see (the window shows it without blocking).
  void error(const QString& title, const QString& message);
  // A short note for the status bar (a tool that did not apply, ...).
  void status(const QString& text);
  // A parameter change was not applied (the re-run failed): panels show the
  // session's config again.
  void configRejected();
  void displayedConfigChanged();
  // A run finished with results in the session (for --screenshot and the tests).
  void detectionFinished(bool ok);
  void seamFinished(bool ok);
  void cloudsOpened(bool ok);
  // computeCalibration finished: ok with computedCalibration(), else `why`.
  void calibrationComputed(bool ok, const QString& why);
  void recentFileUsed(const QString& path);

 private:
  void startRerun();
  void startDetection(const Config& config, const QString& title, EdgeStage from);
  void applyConfigOnly(const Config& config);
  void reportScaled(const QStringList& scaled);
  void log(LogLevel level, const QString& text) { emit logMessage(level, text); }

  Session session_;
  JobRunner jobs_;
  QTimer rerun_timer_;
  std::optional<Config> pending_config_;
  bool edge_job_running_ = false;  // the job running is a detection or a re-run
  std::optional<calib::CalibrationFile> computed_calibration_;
  double last_engine_ms_ = 0;
  QString opened_original_path_;
  bool recovering_ = false;  // the session being opened (and re-detected) is a recovery file
  // The lines of a session being opened, put back after its re-detection.
  struct RestoreLines {
    std::vector<edit::EditableLine> lines, deleted;
    int next_hand_uid = edit::kHandUidBase;
  };
  std::optional<RestoreLines> restore_lines_;
};

}  // namespace seamline::app
