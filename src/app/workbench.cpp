#include "app/workbench.h"

#include <QFileInfo>

#include <chrono>

#include "app/commands/line_edit_command.h"
#include "app/commands/replace_detection_command.h"
#include "app/commands/set_kept_command.h"
#include "app/session_file.h"
#include "calib/calibration_file.h"
#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "core/lines_file.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"
#include "edges/passthrough.h"
#include "app/commands/path_edit_command.h"
#include "seam/color_mask.h"
#include "seam/path_file.h"
#include "seam/seam_pipeline.h"

namespace seamline::app {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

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

// A cloud file in metres: the engine works in metres, and a cloud in millimetres
// would only give "no plane found". Such a cloud is scaled, and `scaled` says why.
PointCloud loadInMetres(const QString& path, QStringList& scaled) {
  PointCloud cloud = loadCloud(path.toStdString());
  try {
    checkCloudIsInMetres(cloud, path.toStdString());
  } catch (const Error& e) {
    scaleCloud(cloud, 0.001);
    scaled << QString::fromStdString(e.what());
  }
  return cloud;
}

}  // namespace

void Workbench::reportScaled(const QStringList& scaled) {
  for (const QString& why : scaled) {
    log(LogLevel::Warning, tr("%1 It was opened scaled by 0.001, in metres.").arg(why));
    emit error(tr("Cloud scaled to metres"), tr("%1\n\nIt was opened scaled by 0.001, in metres.").arg(why));
  }
}

Workbench::Workbench(QObject* parent) : QObject(parent) {
  rerun_timer_.setSingleShot(true);
  rerun_timer_.setInterval(400);
  connect(&rerun_timer_, &QTimer::timeout, this, &Workbench::startRerun);
  connect(&session_, &Session::detectionChanged, this, [this] {
    if (!pending_config_) emit displayedConfigChanged();
  });
}

Workbench::~Workbench() { jobs_.cancel(); }

void Workbench::openClouds(const QStringList& paths) {
  if (paths.isEmpty()) return;
  if (jobs_.busy()) {
    emit error(tr("Busy"), tr("Wait for \"%1\" to finish, or cancel it, before opening clouds.").arg(jobs_.title()));
    emit cloudsOpened(false);
    return;
  }
  auto cloud = std::make_shared<PointCloud>();
  auto sources = std::make_shared<std::vector<CloudSource>>();
  auto scaled = std::make_shared<QStringList>();
  jobs_.start(
      tr("Open %1").arg(QFileInfo(paths.front()).fileName()),
      [paths, cloud, sources, scaled](Progress& progress) {
        std::vector<PointCloud> clouds;
        for (int i = 0; i < paths.size(); ++i) {
          Progress::Span span(&progress, double(i) / paths.size(), double(i + 1) / paths.size(), "loading");
          const QString path = QFileInfo(paths[i]).absoluteFilePath();
          clouds.push_back(loadInMetres(path, *scaled));
          progress.throwIfCancelled();
          sources->push_back(CloudSource{path, QFileInfo(path).size(), fileSha256(path)});
        }
        *cloud = concatenateClouds(std::move(clouds));
      },
      [this, paths, cloud, sources, scaled](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          if (outcome.status == JobOutcome::Status::Failed) {
            log(LogLevel::Error, tr("Open failed: %1").arg(outcome.error));
            emit error(tr("Cannot open the cloud"), outcome.error);
          } else {
            log(LogLevel::Info, tr("Opening cancelled"));
          }
          emit cloudsOpened(false);
          return;
        }
        session_.setCamera(CameraState{});  // a new cloud starts from the sensor's view
        session_.setClouds(*sources, cloud);
        session_.setFilePath(QString());
        log(LogLevel::Info, tr("Loaded %1 points (%2 with coordinates%3) from %4 in %5 ms")
                                .arg(cloud->size())
                                .arg(countFinite(*cloud))
                                .arg(cloud->isOrganized() ? tr(", organized %1x%2").arg(cloud->width).arg(cloud->height)
                                                          : QString())
                                .arg(paths.join(", "))
                                .arg(outcome.ms, 0, 'f', 0));
        reportScaled(*scaled);
        for (const auto& p : paths) emit recentFileUsed(QFileInfo(p).absoluteFilePath());
        emit cloudsOpened(true);
      });
}

void Workbench::detect() {
  if (!session_.hasCloud()) {
    emit error(tr("Nothing to detect"), tr("Open a cloud first (File > Open cloud)."));
    emit detectionFinished(false);
    return;
  }
  const Config config = displayedConfig();
  pending_config_.reset();
  rerun_timer_.stop();
  if (jobs_.busy()) jobs_.cancel();
  jobs_.wait();
  startDetection(config, tr("Detect seams"), EdgeStage::PassThrough);
}

void Workbench::requestConfig(const Config& config) {
  pending_config_ = config;
  emit displayedConfigChanged();
  rerun_timer_.start();
}

std::vector<std::uint8_t> Workbench::previewPassThrough(const PassThroughParams& params, std::size_t* kept) const {
  const auto cloud = session_.cloud();
  std::vector<std::uint8_t> inside(cloud ? cloud->size() : 0, 0);
  if (kept) *kept = 0;
  if (!cloud) return inside;
  try {
    const auto indices =
        edges::passThrough(*cloud, params, edges::viewpointFor(*cloud, session_.config().edges.viewpoint));
    for (auto i : indices) inside[i] = 1;
    if (kept) *kept = indices.size();
  } catch (const Error&) {
    // Nothing left inside: every point greyed, none kept.
  }
  return inside;
}

void Workbench::applyConfigNow(const Config& config) {
  pending_config_ = config;
  rerun_timer_.stop();
  emit displayedConfigChanged();
  startRerun();
}

void Workbench::applyConfigOnly(const Config& config) {
  const QStringList changes = changedKeys(session_.config(), config);
  if (changes.isEmpty()) return;
  Detection d = session_.detection();
  d.config = config;
  session_.undoStack()->push(new ReplaceDetectionCommand(&session_, d, tr("Change %1").arg(changes.join(", "))));
}

void Workbench::startRerun() {
  if (!pending_config_) return;
  if (jobs_.busy()) {
    // A running detection is obsolete: its completion starts this re-run. Any
    // other job (an open, a colour seam, a calibration) finishes first; the
    // change waits another pause.
    if (edge_job_running_)
      jobs_.cancel();
    else
      rerun_timer_.start();
    return;
  }
  const Config config = *pending_config_;
  pending_config_.reset();
  const EdgeStage from =
      session_.result() && session_.hasCloud() ? firstAffectedStage(session_.config().edges, config.edges) : EdgeStage::None;
  if (from == EdgeStage::None) {
    applyConfigOnly(config);
    return;
  }
  const QStringList changes = changedKeys(session_.config(), config);
  startDetection(config, tr("Change %1").arg(changes.join(", ")), from);
}

void Workbench::startDetection(const Config& config, const QString& title, EdgeStage from) {
  auto cloud = session_.cloud();
  auto previous = session_.result();
  auto next = std::make_shared<edges::EdgeResult>();
  auto engineMs = std::make_shared<double>(0);
  edge_job_running_ = true;
  jobs_.start(
      title,
      [cloud, previous, next, config, from, engineMs](Progress& progress) {
        // A copy shares the big stage outputs; the re-run replaces what changes.
        if (previous) *next = *previous;
        const auto t0 = std::chrono::steady_clock::now();
        edges::rerunEdgePipeline(*cloud, config.edges, from, *next, &progress);
        *engineMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      },
      [this, next, config, from, title, engineMs](const JobOutcome& outcome) {
        edge_job_running_ = false;
        if (outcome.status == JobOutcome::Status::Cancelled) {
          log(LogLevel::Info, tr("%1: cancelled; the previous result is unchanged").arg(title));
          emit detectionFinished(false);
          if (pending_config_) startRerun();
          return;
        }
        if (outcome.status == JobOutcome::Status::Failed) {
          log(LogLevel::Error, tr("%1 failed: %2").arg(title, outcome.error));
          restore_lines_.reset();
          if (from == EdgeStage::PassThrough && title == tr("Detect seams"))
            emit error(tr("Detection failed"), outcome.error);
          else
            emit configRejected();
          emit displayedConfigChanged();
          emit detectionFinished(false);
          if (pending_config_) startRerun();
          return;
        }
        last_engine_ms_ = *engineMs;
        // The colour seam stays as it was: this run is about the edges.
        Detection d = session_.detection();
        d.config = config;
        d.config.seam = session_.config().seam;
        d.result = next;
        int concave = 0;
        for (const auto& l : next->lines) concave += l.concave;
        QStringList stages;
        for (const auto& [name, ms] : next->timings_ms) stages << QString("%1 %2").arg(qs(name)).arg(ms, 0, 'f', 1);
        const QString ran = from == EdgeStage::PassThrough ? tr("ran") : tr("re-ran from the %1 stage").arg(stageName(from));
        log(LogLevel::Info, tr("%1: %2 planes, %3 lines (%4 concave), %5 corners; %6 in %7 ms of engine time "
                               "(per stage, ms: %8)")
                                .arg(title)
                                .arg(next->planes.size())
                                .arg(next->lines.size())
                                .arg(concave)
                                .arg(next->corners.size())
                                .arg(ran)
                                .arg(*engineMs, 0, 'f', 1)
                                .arg(stages.join(", ")));
        // The measured sampling and the parameters derived from it, as the CLI prints
        // them: a user tuning a key set to 0 sees what it stood for.
        log(LogLevel::Info, tr("%1: %2").arg(title, qs(edges::describeScale(*next))));
        for (const auto& p : next->planes)
          if (!p.oriented_by_viewpoint)
            log(LogLevel::Warning, tr("Plane %1 passes through the viewpoint: its free-space side is a guess "
                                      "(set viewpoint.position for clouds in a world frame)")
                                       .arg(p.id));
        std::vector<edit::EditableLine> unmatched;
        if (restore_lines_) {
          // Opening a session: the saved lines return onto the same seams, found by
          // where they were detected.
          const RestoreLines saved = std::move(*restore_lines_);
          restore_lines_.reset();
          d.lines = edit::LineSet::restore(saved.lines, saved.deleted, saved.next_hand_uid, *next, &unmatched);
          session_.setDetection(d);
          if (recovering_)
            session_.markModified();  // restored work is still unsaved
          else
            session_.markSaved();
          recovering_ = false;
        } else {
          d.lines = edit::LineSet::fromDetection(*next, session_.lines(), &unmatched);
          session_.undoStack()->push(new ReplaceDetectionCommand(&session_, d, title));
        }
        for (const auto& u : unmatched)
          log(LogLevel::Warning,
              u.edited ? tr("Line %1 (edited) matches no detected seam any more: it stays, as a line drawn by hand "
                            "(now line %2)").arg(u.origin).arg(qs(edit::lineLabel(u.uid)))
                       : tr("A saved line matches no detected seam any more (the cloud or the engine changed): "
                            "%1 mm long, it is not shown").arg(u.length() * 1000, 0, 'f', 1));
        emit displayedConfigChanged();
        emit detectionFinished(true);
        if (pending_config_) startRerun();
      });
}

void Workbench::cancel() {
  pending_config_.reset();
  rerun_timer_.stop();
  jobs_.cancel();
  emit displayedConfigChanged();
}

bool Workbench::exportLines(const ExportRequest& request) {
  if (session_.lines().empty()) {
    emit error(tr("Nothing to export"), tr("There are no lines: detect seams first (Ctrl+D)."));
    return false;
  }
  if (request.robot_frame && !session_.calibration()) {
    emit error(tr("No calibration"), tr("The robot frame needs a calibration: load one first (File > Load calibration)."));
    return false;
  }
  const SimilarityTransform* robot = request.robot_frame ? &session_.calibration()->transform : nullptr;
  const LinesFile file = edit::toLinesFile(session_.lines(), request.choice, session_.selection(), robot);
  if (file.lines.empty()) {
    emit error(tr("Nothing to export"), tr("No line matches the choice (for example no line is kept or selected)."));
    return false;
  }
  try {
    writeLinesFile(file, request.path.toStdString());
  } catch (const Error& e) {
    emit error(tr("Export failed"), qs(e.what()));
    return false;
  }
  log(LogLevel::Info, tr("Exported %1 line(s) to %2 (frame: %3)").arg(file.lines.size()).arg(request.path, qs(file.frame)));
  return true;
}

SessionData Workbench::sessionData() const {
  SessionData d;
  d.clouds = session_.sources();
  d.config = session_.config();
  d.detected = session_.result() != nullptr;
  d.lines = session_.lines().lines();
  d.deleted = session_.lines().deleted();
  d.next_hand_uid = session_.lines().nextHandUid();
  d.paths = session_.paths();
  d.calibration = session_.calibration();
  d.calibration_path = session_.calibrationPath();
  d.camera = session_.camera();
  d.original_path = session_.filePath();
  return d;
}

bool Workbench::saveSession(const QString& path) {
  SessionData d = sessionData();
  d.original_path.clear();
  try {
    writeSessionFile(d, path);
  } catch (const Error& e) {
    emit error(tr("Cannot save the session"), qs(e.what()));
    return false;
  }
  session_.setFilePath(QFileInfo(path).absoluteFilePath());
  session_.markSaved();
  log(LogLevel::Info, tr("Saved the session to %1").arg(path));
  emit recentFileUsed(QFileInfo(path).absoluteFilePath());
  return true;
}

void Workbench::openSession(const QString& path, bool recovery) {
  if (jobs_.busy()) {
    emit error(tr("Busy"), tr("Wait for \"%1\" to finish, or cancel it, before opening a session.").arg(jobs_.title()));
    emit cloudsOpened(false);
    return;
  }
  SessionData data;
  try {
    data = readSessionFile(path);
  } catch (const Error& e) {
    log(LogLevel::Error, tr("Open session failed: %1").arg(qs(e.what())));
    emit error(tr("Cannot open the session"), qs(e.what()));
    emit cloudsOpened(false);
    return;
  }
  auto cloud = std::make_shared<PointCloud>();
  auto hashes = std::make_shared<std::vector<QByteArray>>();
  auto scaled = std::make_shared<QStringList>();
  const auto shared = std::make_shared<SessionData>(std::move(data));
  const QString absolute = QFileInfo(path).absoluteFilePath();
  jobs_.start(
      tr("Open %1").arg(QFileInfo(path).fileName()),
      [shared, cloud, hashes, scaled](Progress& progress) {
        std::vector<PointCloud> clouds;
        const auto& sources = shared->clouds;
        for (std::size_t i = 0; i < sources.size(); ++i) {
          Progress::Span span(&progress, double(i) / sources.size(), double(i + 1) / sources.size(), "loading");
          clouds.push_back(loadInMetres(sources[i].path, *scaled));
          hashes->push_back(fileSha256(sources[i].path));
        }
        if (!clouds.empty()) *cloud = concatenateClouds(std::move(clouds));
      },
      [this, shared, cloud, hashes, scaled, absolute, recovery](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          if (outcome.status == JobOutcome::Status::Failed) {
            // The error names a cloud of the session: say which session it is.
            const QString why = tr("%1: %2").arg(QFileInfo(absolute).fileName(), outcome.error);
            log(LogLevel::Error, tr("Open session failed: %1").arg(why));
            emit error(tr("Cannot open the session"), why);
          }
          emit cloudsOpened(false);
          return;
        }
        reportScaled(*scaled);
        const SessionData& d = *shared;
        for (std::size_t i = 0; i < d.clouds.size(); ++i)
          if ((*hashes)[i] != d.clouds[i].sha256)
            log(LogLevel::Warning, tr("%1 changed since the session was saved (its SHA-256 differs): the seams may "
                                      "differ from the saved ones").arg(d.clouds[i].path));
        std::vector<CloudSource> sources = d.clouds;
        for (std::size_t i = 0; i < sources.size(); ++i) {
          sources[i].sha256 = (*hashes)[i];
          sources[i].bytes = QFileInfo(sources[i].path).size();
        }
        session_.setCamera(d.camera);  // before the clouds: the view takes it when it shows them
        session_.setClouds(sources, d.clouds.empty() ? nullptr : cloud);
        Detection det;
        det.config = d.config;
        det.paths = d.paths;
        session_.setDetection(det);
        session_.setCalibration(d.calibration, d.calibration_path);
        session_.setFilePath(recovery ? d.original_path : absolute);
        session_.markSaved();
        opened_original_path_ = d.original_path;
        recovering_ = recovery;
        if (recovery) session_.markModified();
        emit displayedConfigChanged();
        log(LogLevel::Info, tr("Opened the session %1").arg(absolute));
        if (!recovery) emit recentFileUsed(absolute);
        // The re-detection starts before cloudsOpened, so that a listener sees it running.
        if (d.detected && session_.hasCloud()) {
          restore_lines_ = RestoreLines{d.lines, d.deleted, d.next_hand_uid};
          startDetection(d.config, tr("Detect seams"), EdgeStage::PassThrough);
        }
        emit cloudsOpened(true);
      });
}

bool Workbench::loadCalibration(const QString& path) {
  try {
    session_.setCalibration(calib::readCalibrationFile(path.toStdString()), QFileInfo(path).absoluteFilePath());
  } catch (const Error& e) {
    log(LogLevel::Error, tr("Load calibration failed: %1").arg(qs(e.what())));
    emit error(tr("Cannot load the calibration"), qs(e.what()));
    return false;
  }
  const auto& c = *session_.calibration();
  log(LogLevel::Info, tr("Calibration %1 loaded (rms %2 mm, scale %3): exports can use the robot frame")
                          .arg(path)
                          .arg(c.rms * 1000, 0, 'f', 2)
                          .arg(c.transform.scale, 0, 'g', 6));
  for (const auto& w : c.warnings) log(LogLevel::Warning, qs(w));
  return true;
}

void Workbench::computeCalibration(const std::vector<calib::PointPair>& pairs, const calib::CalibrationOptions& options) {
  if (jobs_.busy()) {
    emit calibrationComputed(false, tr("Wait for \"%1\" to finish, or cancel it.").arg(jobs_.title()));
    return;
  }
  auto result = std::make_shared<calib::CalibrationFile>();
  jobs_.start(
      tr("Compute the calibration"),
      [pairs, options, result](Progress&) { *result = calib::calibrate(pairs, options); },
      [this, result, n = pairs.size(), scale = options.estimate_scale](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          const QString why = outcome.status == JobOutcome::Status::Failed ? outcome.error : tr("cancelled");
          log(LogLevel::Error, tr("Calibration: %1").arg(why));
          emit calibrationComputed(false, why);
          return;
        }
        computed_calibration_ = *result;
        log(LogLevel::Info, tr("Calibration from %1 pairs (%2): rms %3 mm, scale %4")
                                .arg(n)
                                .arg(scale ? tr("with scale") : tr("rigid"))
                                .arg(result->rms * 1000, 0, 'f', 3)
                                .arg(result->transform.scale, 0, 'g', 8));
        for (const auto& w : result->warnings) log(LogLevel::Warning, tr("Calibration: %1").arg(qs(w)));
        emit calibrationComputed(true, QString());
      });
}

void Workbench::applyCalibration(const calib::CalibrationFile& calibration, const QString& source) {
  session_.setCalibration(calibration, source.isEmpty() ? QString() : QFileInfo(source).absoluteFilePath());
  log(LogLevel::Info, tr("Calibration applied to the session (rms %1 mm): exports can use the robot frame")
                          .arg(calibration.rms * 1000, 0, 'f', 3));
}

void Workbench::clearCalibration() { session_.setCalibration(std::nullopt, QString()); }

void Workbench::setKept(const std::vector<int>& uids, bool kept) {
  std::vector<int> changing;
  for (int uid : uids) {
    const edit::EditableLine* l = session_.lines().find(uid);
    if (l && l->kept != kept) changing.push_back(uid);
  }
  if (!changing.empty()) session_.undoStack()->push(new SetKeptCommand(&session_, changing, kept));
}

bool Workbench::applyEdit(const std::function<edit::LineEdit(const edit::LineSet&)>& tool) {
  edit::LineEdit e;
  try {
    e = tool(session_.lines());
  } catch (const Error& err) {
    log(LogLevel::Warning, qs(err.what()));
    emit status(qs(err.what()));
    return false;
  }
  if (e.empty()) return false;
  session_.undoStack()->push(new LineEditCommand(&session_, std::move(e)));
  return true;
}

std::vector<std::uint8_t> Workbench::previewColourMask(const SeamParams& params, std::size_t* marked) const {
  if (marked) *marked = 0;
  const auto cloud = session_.cloud();
  if (!cloud || !cloud->hasColor()) return {};
  std::vector<std::uint8_t> mask;
  try {
    mask = seam::colourMask(*cloud, params);
  } catch (const Error&) {
    return {};
  }
  if (marked)
    for (auto m : mask) *marked += m;
  return mask;
}

void Workbench::extractSeam(const SeamParams& params) {
  if (!session_.hasCloud()) {
    emit error(tr("Nothing to extract"), tr("Open a cloud with colour first (File > Open cloud)."));
    emit seamFinished(false);
    return;
  }
  if (jobs_.busy()) {
    emit error(tr("Busy"), tr("Wait for \"%1\" to finish, or cancel it.").arg(jobs_.title()));
    emit seamFinished(false);
    return;
  }
  auto cloud = session_.cloud();
  auto previous = session_.seamResult();
  const SeamStage from = previous ? firstAffectedSeamStage(session_.config().seam, params) : SeamStage::Mask;
  auto next = std::make_shared<seam::SeamResult>();
  jobs_.start(
      tr("Extract the colour seam"),
      [cloud, previous, next, params, from](Progress& progress) {
        if (previous) *next = *previous;
        seam::rerunSeamPipeline(*cloud, params, from == SeamStage::None ? SeamStage::Frames : from, *next, &progress);
      },
      [this, next, params](const JobOutcome& outcome) {
        if (!outcome.ok()) {
          if (outcome.status == JobOutcome::Status::Failed) {
            log(LogLevel::Error, tr("Colour seam: %1").arg(outcome.error));
            emit error(tr("No colour seam"), outcome.error);
          } else {
            log(LogLevel::Info, tr("Colour seam: cancelled; the previous path is unchanged"));
          }
          emit seamFinished(false);
          return;
        }
        QStringList counts, stages;
        for (const auto& [name, n] : next->counts) counts << QString("%1 %2").arg(qs(name)).arg(n);
        for (const auto& [name, ms] : next->timings_ms) stages << QString("%1 %2").arg(qs(name)).arg(ms, 0, 'f', 1);
        log(LogLevel::Info, tr("Colour seam: a path of %1 mm in %2 samples%3, spline residual %4 mm rms; points after "
                               "each stage: %5; ms per stage: %6")
                                .arg(pathLength(next->path) * 1000, 0, 'f', 1)
                                .arg(next->path.size())
                                .arg(next->closed ? tr(" (a closed loop)") : QString())
                                .arg(next->spline.residual_rms * 1000, 0, 'f', 3)
                                .arg(counts.join(", "), stages.join(", ")));
        Detection d = session_.detection();
        d.config.seam = params;
        d.seam = next;
        d.paths = {OrientedPath{0, next->path, std::string()}};
        session_.undoStack()->push(new ReplaceDetectionCommand(&session_, d, tr("Extract the colour seam")));
        emit seamFinished(true);
      });
}

bool Workbench::applyPathEdit(const std::function<std::vector<OrientedPath>(const std::vector<OrientedPath>&)>& tool,
                              const QString& text) {
  std::vector<OrientedPath> after;
  try {
    after = tool(session_.paths());
  } catch (const Error& err) {
    log(LogLevel::Warning, qs(err.what()));
    emit status(qs(err.what()));
    return false;
  }
  session_.undoStack()->push(new PathEditCommand(&session_, std::move(after), text));
  return true;
}

bool Workbench::exportPath(const QString& path, bool robot_frame) {
  if (session_.paths().empty()) {
    emit error(tr("Nothing to export"), tr("There is no colour-seam path: extract one first."));
    return false;
  }
  if (robot_frame && !session_.calibration()) {
    emit error(tr("No calibration"), tr("The robot frame needs a calibration: load one first (File > Load calibration)."));
    return false;
  }
  const SimilarityTransform* robot = robot_frame ? &session_.calibration()->transform : nullptr;
  try {
    if (session_.paths().size() == 1) {
      seam::writePathFile(session_.paths().front().points, robot, path.toStdString());
    } else {
      throw Error("several paths: not written (one path per file in this version)");
    }
  } catch (const Error& e) {
    emit error(tr("Export failed"), qs(e.what()));
    return false;
  }
  log(LogLevel::Info, tr("Exported the colour-seam path (%1 samples) to %2 (frame: %3)")
                          .arg(session_.paths().front().points.size())
                          .arg(path, robot ? "robot" : "sensor"));
  return true;
}

bool Workbench::loadConfigFile(const QString& path) {
  std::vector<std::string> warnings;
  Config config;
  try {
    config = seamline::loadConfigFile(path.toStdString(), Config{}, &warnings);
  } catch (const Error& e) {
    // The loader's messages name the key, not always the file.
    const QString why = tr("%1: %2").arg(QFileInfo(path).fileName(), qs(e.what()));
    log(LogLevel::Error, tr("Load configuration failed: %1").arg(why));
    emit error(tr("Cannot load the configuration"), why);
    return false;
  }
  for (const auto& w : warnings) log(LogLevel::Warning, qs(w));
  log(LogLevel::Info, tr("Configuration %1 loaded").arg(path));
  applyConfigNow(config);  // one action, no pause: re-run now (or just take it, before a detection)
  return true;
}

bool Workbench::saveConfigFile(const QString& path) {
  try {
    seamline::saveConfigFile(displayedConfig(), path.toStdString());
  } catch (const Error& e) {
    emit error(tr("Cannot save the configuration"), qs(e.what()));
    return false;
  }
  log(LogLevel::Info, tr("Configuration saved to %1").arg(path));
  return true;
}

void Workbench::resetConfig() { requestConfig(Config{}); }

}  // namespace seamline::app
