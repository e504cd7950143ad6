#pragma once
// Edge detection in the workbench: a full detection, the re-run after a
// parameter change (from the first stage it affects, after a pause), the
// re-detection of an opened session, the configuration files. Each run is a job
// of the gate; its result lands in the session as one undo step (an opened
// session's as its starting state). A cancelled or failed run changes nothing.
#include <QObject>
#include <QTimer>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "app/jobs/rerun_memory.h"
#include "app/session.h"
#include "core/config.h"

namespace seamline::edges {
struct EdgeResult;
}

namespace seamline::app {

class JobGate;
class Notices;

// The lines of a saved session, put back onto the seams its re-detection finds.
struct SavedLines {
  std::vector<edit::EditableLine> lines, deleted;
  int next_hand_uid = edit::kHandUidBase;
  bool recovery = false;  // restored work stays unsaved
};

class DetectionJobs : public QObject {
  Q_OBJECT
 public:
  DetectionJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent = nullptr);

  // Pause after the last parameter change before the re-run starts.
  void setRerunDelay(int ms) { rerun_timer_.setInterval(ms); }
  // Engine time of the last detection or re-run (only the stages that ran).
  double lastEngineMs() const { return last_engine_ms_; }
  // What the parameters panel shows: the change waiting for its re-run, or the session's config.
  const Config& displayedConfig() const { return pending_config_ ? *pending_config_ : session_->config(); }
  bool hasPendingConfig() const { return pending_config_.has_value(); }
  // The points a pass-through would keep (1 per cloud point) and how many: for the
  // box's live preview (a pass over the cloud: milliseconds, on the UI thread).
  std::vector<std::uint8_t> previewPassThrough(const PassThroughParams& params, std::size_t* kept) const;
  // The change now, without the pause of a parameter edit (the pass-through box's Apply).
  void applyConfigNow(const Config& config);
  // An opened session's detection with its config; `saved` goes back onto the seams.
  void redetectOpened(const Config& config, SavedLines saved);

 public slots:
  // A running detection is cancelled and this one follows it; refused while another job runs.
  void detect();
  // The parameters panel's config: after a pause, re-run from the first stage it
  // affects (or just take it, when nothing was detected yet).
  void requestConfig(const Config& config);
  // The running edge job and the change waiting for its re-run.
  void cancel();
  bool loadConfigFile(const QString& path);
  bool saveConfigFile(const QString& path);
  void resetConfig() { requestConfig(Config{}); }

 public:
  // What the results keep for fast re-runs, and when it goes (tests set its probe).
  RerunMemory& rerunMemory() { return rerun_memory_; }

 signals:
  // A run finished (ok: its result is in the session), for --screenshot and the tests.
  void finished(bool ok);
  // A parameter change was not applied (its re-run failed): panels show the session's config again.
  void configRejected();
  void displayedConfigChanged();

 private:
  // What a finished run's result does to the session: one undo step, or an opened session's start.
  using Land = std::function<void(Detection&, const edges::EdgeResult&)>;
  void startRerun();
  void start(const Config& config, const QString& title, EdgeStage from, bool full, Land land);
  void applyConfigOnly(const Config& config);
  void logRun(const QString& title, EdgeStage from, const edges::EdgeResult& result, double ms);
  void landAsUndoStep(Detection& d, const edges::EdgeResult& result, const QString& title);
  void reportUnmatched(const std::vector<edit::EditableLine>& unmatched);
  void reportDropped(const std::optional<RerunMemory::Dropped>& dropped);

  Session* session_;
  JobGate* gate_;
  Notices* notices_;
  QTimer rerun_timer_;
  std::optional<Config> pending_config_;
  bool detect_after_cancel_ = false;  // detect() cancelled a run: it starts when that one ends
  double last_engine_ms_ = 0;
  RerunMemory rerun_memory_;
};

}  // namespace seamline::app
