#include "app/jobs/detection_jobs.h"

#include <QFileInfo>

#include <chrono>
#include <map>
#include <memory>

#include "app/commands/replace_detection_command.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/seam_paths.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"
#include "edges/passthrough.h"

namespace seamline::app {

namespace {

// "planes.voxel_size 0.005 -> 0.006" for each changed key, for undo texts and the log.
QStringList changedKeys(const Config& before, const Config& after) {
  QStringList out;
  for (const auto& p : configParams()) {
    const ParamValue a = p.get(before), b = p.get(after);
    if (a != b) out << QString("%1 %2 -> %3").arg(qs(p.key), qs(describeParamValue(a)), qs(describeParamValue(b)));
  }
  return out;
}

QString stageName(EdgeStage s) {
  switch (s) {
    case EdgeStage::PassThrough: return "pass-through";
    case EdgeStage::Planes: return "planes";
    case EdgeStage::Merge: return "merge";
    case EdgeStage::Points: return "inliers";
    case EdgeStage::Lines: return "lines";
    case EdgeStage::Corners: return "corners";
    case EdgeStage::None: break;
  }
  return "nothing";
}

bool isEdgeJob(JobKind k) { return k == JobKind::Detect || k == JobKind::Rerun; }

}  // namespace

DetectionJobs::DetectionJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent)
    : QObject(parent), session_(session), gate_(gate), notices_(notices) {
  rerun_timer_.setSingleShot(true);
  rerun_timer_.setInterval(400);
  connect(&rerun_timer_, &QTimer::timeout, this, &DetectionJobs::startRerun);
  connect(session_, &Session::detectionChanged, this, [this] {
    if (!pending_config_) emit displayedConfigChanged();
  });
}

void DetectionJobs::detect() {
  if (!session_->hasCloud()) {
    emit notices_->error(tr("Nothing to detect"), tr("Open a cloud first (File > Open cloud)."));
    emit finished(false);
    return;
  }
  const Config config = displayedConfig();
  pending_config_.reset();
  rerun_timer_.stop();
  if (gate_->busy() && gate_->kind() == JobKind::Clearance) {
    // The torch check (started by itself after a change) gives way: the
    // detection changes the seams, and the check runs again after it.
    gate_->cancel();
    auto once = std::make_shared<QMetaObject::Connection>();
    *once = connect(gate_, &JobGate::finished, this, [this, once] {
      disconnect(*once);
      QTimer::singleShot(0, this, &DetectionJobs::detect);
    });
    return;
  }
  if (gate_->busy()) {
    if (!isEdgeJob(gate_->kind())) {
      emit notices_->error(tr("Busy"),
                           tr("Wait for \"%1\" to finish, or cancel it, before detecting.").arg(gate_->title()));
      emit finished(false);
      return;
    }
    // The running detection is obsolete: this one starts when it has ended.
    pending_config_ = config;
    detect_after_cancel_ = true;
    gate_->cancel();
    return;
  }
  const QString title = tr("Detect seams");
  start(config, title, EdgeStage::PassThrough, true,
        [this, title](Detection& d, const edges::EdgeResult& r) { landAsUndoStep(d, r, title); });
}

void DetectionJobs::requestConfig(const Config& config) {
  pending_config_ = config;
  emit displayedConfigChanged();
  rerun_timer_.start();
}

std::vector<std::uint8_t> DetectionJobs::previewPassThrough(const PassThroughParams& params, std::size_t* kept) const {
  const auto cloud = session_->cloud();
  std::vector<std::uint8_t> inside(cloud ? cloud->size() : 0, 0);
  if (kept) *kept = 0;
  if (!cloud) return inside;
  try {
    const auto indices =
        edges::passThrough(*cloud, params, edges::viewpointFor(*cloud, session_->config().edges.viewpoint));
    for (auto i : indices) inside[i] = 1;
    if (kept) *kept = indices.size();
  } catch (const Error&) {
    // Nothing left inside: every point greyed, none kept.
  }
  return inside;
}

void DetectionJobs::applyConfigNow(const Config& config) {
  pending_config_ = config;
  rerun_timer_.stop();
  emit displayedConfigChanged();
  startRerun();
}

void DetectionJobs::applyConfigOnly(const Config& config) {
  const QStringList changes = changedKeys(session_->config(), config);
  if (changes.isEmpty()) return;
  Detection d = session_->detection();
  d.config = config;
  session_->undoStack()->push(new ReplaceDetectionCommand(session_, d, tr("Change %1").arg(changes.join(", "))));
}

void DetectionJobs::startRerun() {
  if (!pending_config_) return;
  if (gate_->busy()) {
    // A running detection is obsolete: its completion starts this re-run. Any
    // other job (an open, a colour seam, a calibration) finishes first; the
    // change waits another pause.
    if (isEdgeJob(gate_->kind()))
      gate_->cancel();
    else
      rerun_timer_.start();
    return;
  }
  const Config config = *pending_config_;
  pending_config_.reset();
  if (detect_after_cancel_) {
    detect_after_cancel_ = false;
    const QString title = tr("Detect seams");
    start(config, title, EdgeStage::PassThrough, true,
          [this, title](Detection& d, const edges::EdgeResult& r) { landAsUndoStep(d, r, title); });
    return;
  }
  const EdgeStage from = session_->result() && session_->hasCloud()
                             ? firstAffectedStage(session_->config().edges, config.edges)
                             : EdgeStage::None;
  if (from == EdgeStage::None) {
    applyConfigOnly(config);
    return;
  }
  const QString title = tr("Change %1").arg(changedKeys(session_->config(), config).join(", "));
  start(config, title, from, false,
        [this, title](Detection& d, const edges::EdgeResult& r) { landAsUndoStep(d, r, title); });
}

void DetectionJobs::redetectOpened(const Config& config, SavedLines saved) {
  auto kept = std::make_shared<SavedLines>(std::move(saved));
  start(
      config, tr("Detect seams"), EdgeStage::PassThrough, true, [this, kept](Detection& d, const edges::EdgeResult& r) {
        // The saved lines return onto the same seams, found by where they were detected.
        std::vector<edit::EditableLine> unmatched;
        std::map<int, int> uids;
        d.lines = edit::LineSet::restore(kept->lines, kept->deleted, kept->next_hand_uid, r, &unmatched, 0.001, &uids);
        session_->openDetection(d);
        // The seams' own weld settings follow their seams to the uids of this detection.
        WeldSettings weld = session_->weld();
        weld.seams.clear();
        for (const auto& [key, settings] : session_->weld().seams)
          if (key >= kPathSeamKeyBase) weld.seams[key] = settings;  // a path's: paths are not re-detected
        for (const auto& [saved, now] : uids)
          if (const auto it = session_->weld().seams.find(saved); it != session_->weld().seams.end())
            weld.seams[now] = it->second;
        session_->openWeldSettings(weld);
        if (kept->recovery)
          session_->markModified();  // restored work is still unsaved
        else
          session_->markSaved();
        reportUnmatched(unmatched);
      });
}

void DetectionJobs::landAsUndoStep(Detection& d, const edges::EdgeResult& result, const QString& title) {
  std::vector<edit::EditableLine> unmatched;
  d.lines = edit::LineSet::fromDetection(result, session_->lines(), &unmatched);
  // The curved seams: the detection's, unless it found the same ones again (then
  // the operator's trims, reversals and keep flags stay).
  const bool newCurves = !session_->result() || !sameCurves(*session_->result(), result);
  if (newCurves) d.paths = withCurves(d.paths, curvePathsOf(result));
  // The old curves' own weld settings go with them, in the same undo step.
  pushDetection(session_, d, newCurves ? withoutPathWelds(session_->weld(), true) : session_->weld(), title);
  reportUnmatched(unmatched);
}

void DetectionJobs::reportUnmatched(const std::vector<edit::EditableLine>& unmatched) {
  for (const auto& u : unmatched)
    notices_->warning(u.edited ? tr("Line %1 (edited) matches no detected seam any more: it stays, as a line drawn by "
                                    "hand (now line %2)")
                                     .arg(u.origin)
                                     .arg(qs(edit::lineLabel(u.uid)))
                               : tr("A saved line matches no detected seam any more (the cloud or the engine "
                                    "changed): %1 mm long, it is not shown")
                                     .arg(u.length() * 1000, 0, 'f', 1));
}

void DetectionJobs::start(const Config& config, const QString& title, EdgeStage from, bool full, Land land) {
  auto cloud = session_->cloud();
  auto previous = session_->result();
  // Where the run starts: earlier than `from` when the re-run data was dropped.
  if (previous) from = edges::rerunStart(*previous, from);
  auto next = std::make_shared<edges::EdgeResult>();
  auto engineMs = std::make_shared<double>(0);
  gate_->start(
      full ? JobKind::Detect : JobKind::Rerun, title,
      [cloud, previous, next, config, from, engineMs](Progress& progress) {
        // A copy shares the big stage outputs; the re-run replaces what changes.
        if (previous) *next = *previous;
        const auto t0 = std::chrono::steady_clock::now();
        edges::rerunEdgePipeline(*cloud, config.edges, from, *next, &progress);
        *engineMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      },
      [this, cloud, next, config, from, title, full, engineMs, land](const JobOutcome& outcome) {
        if (outcome.ok() && session_->cloud() != cloud) {
          // Another document was opened while the question of its opening was asked.
          notices_->info(tr("%1: its cloud was replaced meanwhile; the result is dropped").arg(title));
          emit finished(false);
          return;
        }
        if (outcome.status == JobOutcome::Status::Cancelled) {
          notices_->info(tr("%1: cancelled; the previous result is unchanged").arg(title));
        } else if (outcome.status == JobOutcome::Status::Failed) {
          emit notices_->logMessage(LogLevel::Error, tr("%1 failed: %2").arg(title, outcome.error));
          if (full)
            emit notices_->error(tr("Detection failed"), outcome.error);
          else
            emit configRejected();
        } else {
          last_engine_ms_ = *engineMs;
          logRun(title, from, *next, *engineMs);
          // The colour seam stays as it was: this run is about the edges.
          Detection d = session_->detection();
          d.config = config;
          d.config.seam = session_->config().seam;
          d.result = next;
          land(d, *next);
          const bool wasShort = rerun_memory_.memoryIsShort();
          const auto dropped = rerun_memory_.landed(*next);
          reportDropped(dropped);
          if (wasShort && !dropped && !rerun_memory_.memoryIsShort())
            notices_->info(tr("Memory is available again: the data for fast re-runs is kept"));
        }
        emit displayedConfigChanged();
        emit finished(outcome.ok());
        if (pending_config_) startRerun();
      });
}

void DetectionJobs::logRun(const QString& title, EdgeStage from, const edges::EdgeResult& r, double ms) {
  int concave = 0;
  for (const auto& l : r.lines) concave += l.concave;
  QStringList stages;
  for (const auto& [name, t] : r.timings_ms) stages << QString("%1 %2").arg(qs(name)).arg(t, 0, 'f', 1);
  const QString ran = from == EdgeStage::PassThrough ? tr("ran") : tr("re-ran from the %1 stage").arg(stageName(from));
  const QString curved = r.cylinders.empty() ? QString()
                                             : tr(", %1 cylinders with %2 curved seams (the lines table's C1, C2...)")
                                                   .arg(r.cylinders.size())
                                                   .arg(r.curves.size());
  notices_->info(
      tr("%1: %2 planes, %3 lines (%4 concave), %5 corners%6; %7 in %8 ms of engine time (per stage, ms: %9)")
          .arg(title)
          .arg(r.planes.size())
          .arg(r.lines.size())
          .arg(concave)
          .arg(r.corners.size())
          .arg(curved)
          .arg(ran)
          .arg(ms, 0, 'f', 1)
          .arg(stages.join(", ")));
  // The measured sampling and the parameters derived from it, as the CLI prints
  // them: a user tuning a key set to 0 sees what it stood for.
  notices_->info(tr("%1: %2").arg(title, qs(edges::describeScale(r))));
  for (const auto& p : r.planes)
    if (!p.oriented_by_viewpoint)
      notices_->warning(tr("Plane %1 passes through the viewpoint: its free-space side is a guess "
                           "(set viewpoint.position for clouds in a world frame)")
                            .arg(p.id));
}

void DetectionJobs::reportDropped(const std::optional<RerunMemory::Dropped>& dropped) {
  if (!dropped) return;
  const double mib = 1 << 20;
  if (dropped->still_short) {  // said after the first drop; no warning per run
    notices_->info(tr("Memory is still short (%1 MiB available, %2 MiB to keep the data for fast re-runs again): "
                      "%3 MiB freed")
                       .arg(double(dropped->available) / mib, 0, 'f', 0)
                       .arg(double(dropped->needed) / mib, 0, 'f', 0)
                       .arg(double(dropped->bytes) / mib, 0, 'f', 1));
    return;
  }
  notices_->warning(tr("Memory is short (%1 MiB available): the data kept for fast re-runs (%2 MiB: the kept points "
                       "and the voxel grids of this detection and of the undo history's) is freed; the next "
                       "parameter change runs the whole detection again (a corners-only change does not)")
                        .arg(double(dropped->available) / mib, 0, 'f', 0)
                        .arg(double(dropped->bytes) / mib, 0, 'f', 1));
}

void DetectionJobs::cancel() {
  pending_config_.reset();
  detect_after_cancel_ = false;
  rerun_timer_.stop();
  if (gate_->busy() && isEdgeJob(gate_->kind())) gate_->cancel();
  emit displayedConfigChanged();
}

bool DetectionJobs::loadConfigFile(const QString& path) {
  std::vector<std::string> warnings;
  Config config;
  try {
    config = seamline::loadConfigFile(path.toStdString(), Config{}, &warnings);
  } catch (const Error& e) {
    // The loader's messages name the key, not always the file.
    const QString why = tr("%1: %2").arg(QFileInfo(path).fileName(), qs(e.what()));
    emit notices_->logMessage(LogLevel::Error, tr("Load configuration failed: %1").arg(why));
    emit notices_->error(tr("Cannot load the configuration"), why);
    return false;
  }
  for (const auto& w : warnings) notices_->warning(qs(w));
  notices_->info(tr("Configuration %1 loaded").arg(path));
  applyConfigNow(config);  // one action, no pause: re-run now (or just take it, before a detection)
  return true;
}

bool DetectionJobs::saveConfigFile(const QString& path) {
  try {
    seamline::saveConfigFile(displayedConfig(), path.toStdString());
  } catch (const Error& e) {
    emit notices_->error(tr("Cannot save the configuration"), qs(e.what()));
    return false;
  }
  notices_->info(tr("Configuration saved to %1").arg(path));
  return true;
}

}  // namespace seamline::app
