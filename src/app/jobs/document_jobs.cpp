#include "app/jobs/document_jobs.h"

#include <QFileInfo>

#include <algorithm>

#include "app/jobs/detection_jobs.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/session.h"
#include "core/cloud_io.h"
#include "core/cloud_loading.h"
#include "core/errors.h"

namespace seamline::app {

// What a loading job hands to the UI thread.
struct DocumentJobs::Loaded {
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  std::vector<CloudSource> sources;  // absolute paths, sizes, hashes
  std::vector<std::string> warnings;
  QString units;  // the cloud looks like millimetres: why (nothing else was loaded)
};

DocumentJobs::DocumentJobs(Session* session, JobGate* gate, Notices* notices, DetectionJobs* detection, QObject* parent)
    : QObject(parent), session_(session), gate_(gate), notices_(notices), detection_(detection) {}

void DocumentJobs::openClouds(const QStringList& paths, double scale) {
  if (paths.isEmpty()) return;
  if (gate_->busy()) {
    emit notices_->error(tr("Busy"),
                         tr("Wait for \"%1\" to finish, or cancel it, before opening clouds.").arg(gate_->title()));
    emit opened(false);
    return;
  }
  auto loaded = std::make_shared<Loaded>();
  gate_->start(JobKind::OpenClouds, tr("Open %1").arg(QFileInfo(paths.front()).fileName()),
               loadWork(paths, std::vector<double>(std::size_t(paths.size()), scale), loaded),
               [this, paths, loaded](const JobOutcome& outcome) {
                 if (outcome.status == JobOutcome::Status::Failed) {
                   emit notices_->logMessage(LogLevel::Error, tr("Open failed: %1").arg(outcome.error));
                   emit notices_->error(tr("Cannot open the cloud"), outcome.error);
                 } else if (outcome.status == JobOutcome::Status::Cancelled) {
                   notices_->info(tr("Opening cancelled"));
                 }
                 if (!outcome.ok()) {
                   emit opened(false);
                   return;
                 }
                 cloudsLoaded(paths, loaded, outcome.ms);
               });
}

void DocumentJobs::cloudsLoaded(const QStringList& paths, const std::shared_ptr<Loaded>& loaded, double ms) {
  if (!loaded->units.isEmpty()) {
    if (confirmScale && confirmScale(loaded->units)) {
      notices_->warning(tr("%1 Opened scaled by 0.001, in metres.").arg(loaded->units));
      openClouds(paths, 0.001);
      return;
    }
    emit notices_->logMessage(LogLevel::Error, tr("Open failed: %1").arg(loaded->units));
    emit notices_->error(tr("Cannot open the cloud"), loaded->units);
    emit opened(false);
    return;
  }
  if (confirmReplace && !confirmReplace()) {
    notices_->info(tr("Not opened: the session stays as it was"));
    emit declined();
    emit opened(false);
    return;
  }
  session_->setCamera(CameraState{});  // a new cloud starts from the sensor's view
  session_->setClouds(loaded->sources, loaded->cloud);
  session_->setFilePath(QString());
  const PointCloud& cloud = *loaded->cloud;
  notices_->info(tr("Loaded %1 points (%2 with coordinates%3) from %4 in %5 ms")
                     .arg(cloud.size())
                     .arg(countFinite(cloud))
                     .arg(cloud.isOrganized() ? tr(", organized %1x%2").arg(cloud.width).arg(cloud.height) : QString())
                     .arg(paths.join(", "))
                     .arg(ms, 0, 'f', 0));
  reportLoaded(*loaded);
  for (const auto& p : paths) emit recentFileUsed(QFileInfo(p).absoluteFilePath());
  emit opened(true);
}

void DocumentJobs::reportLoaded(const Loaded& loaded) {
  for (const auto& w : loaded.warnings) {
    notices_->warning(qs(w));
    emit notices_->status(qs(w));
  }
}

SessionData DocumentJobs::sessionData() const {
  SessionData d;
  d.clouds = session_->sources();
  d.config = session_->config();
  d.detected = session_->result() != nullptr;
  d.lines = session_->lines().lines();
  d.deleted = session_->lines().deleted();
  d.next_hand_uid = session_->lines().nextHandUid();
  d.paths = session_->paths();
  d.calibration = session_->calibration();
  d.calibration_path = session_->calibrationPath();
  d.weld = session_->weld();
  d.camera = session_->camera();
  d.original_path = session_->filePath();
  return d;
}

bool DocumentJobs::saveSession(const QString& path) {
  SessionData d = sessionData();
  d.original_path.clear();
  try {
    writeSessionFile(d, path);
  } catch (const Error& e) {
    emit notices_->error(tr("Cannot save the session"), qs(e.what()));
    return false;
  }
  session_->setFilePath(QFileInfo(path).absoluteFilePath());
  session_->markSaved();
  notices_->info(tr("Saved the session to %1").arg(path));
  emit recentFileUsed(QFileInfo(path).absoluteFilePath());
  return true;
}

bool DocumentJobs::locateMissing(SessionData& data) {
  for (CloudSource& c : data.clouds) {
    if (QFileInfo(c.path).isFile()) continue;
    const QString found = locateCloud ? locateCloud(c.path) : QString();
    if (found.isEmpty()) return false;  // the load names the missing file
    notices_->warning(tr("%1 is not where the session says: %2 is used instead").arg(c.path, found));
    c.path = QFileInfo(found).absoluteFilePath();
  }
  return true;
}

void DocumentJobs::openSession(const QString& path, bool recovery) {
  if (gate_->busy()) {
    emit notices_->error(tr("Busy"),
                         tr("Wait for \"%1\" to finish, or cancel it, before opening a session.").arg(gate_->title()));
    emit opened(false);
    return;
  }
  auto data = std::make_shared<SessionData>();
  try {
    *data = readSessionFile(path);
  } catch (const Error& e) {
    emit notices_->logMessage(LogLevel::Error, tr("Open session failed: %1").arg(qs(e.what())));
    emit notices_->error(tr("Cannot open the session"), qs(e.what()));
    emit opened(false);
    return;
  }
  const bool before =
      std::all_of(data->clouds.begin(), data->clouds.end(), [](const auto& c) { return QFileInfo(c.path).isFile(); });
  const bool relocated = !before && locateMissing(*data);
  QStringList paths;
  std::vector<double> scales;  // as they were opened: a millimetre cloud at its 0.001, one in metres checked again
  for (const auto& c : data->clouds) {
    paths << c.path;
    scales.push_back(c.scale == 1 ? 0 : c.scale);
  }
  auto loaded = std::make_shared<Loaded>();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  gate_->start(JobKind::OpenSession, tr("Open %1").arg(QFileInfo(path).fileName()), loadWork(paths, scales, loaded),
               [this, data, loaded, absolute, recovery, relocated](const JobOutcome& outcome) {
                 if (outcome.status == JobOutcome::Status::Failed) {
                   // The error names a cloud of the session: say which session it is.
                   const QString why = tr("%1: %2").arg(QFileInfo(absolute).fileName(), outcome.error);
                   emit notices_->logMessage(LogLevel::Error, tr("Open session failed: %1").arg(why));
                   emit notices_->error(tr("Cannot open the session"), why);
                 }
                 if (!outcome.ok()) {
                   emit opened(false);
                   return;
                 }
                 sessionLoaded(absolute, data, loaded, recovery, relocated);
               });
}

void DocumentJobs::sessionLoaded(const QString& absolute, const std::shared_ptr<SessionData>& data,
                                 const std::shared_ptr<Loaded>& loaded, bool recovery, bool relocated) {
  if (!loaded->units.isEmpty()) {
    // A cloud the session has in metres as it is (not scaled) looks like
    // millimetres now: the file changed behind it, in another unit.
    emit notices_->error(tr("Cannot open the session"),
                         tr("%1: %2").arg(QFileInfo(absolute).fileName(), loaded->units));
    emit opened(false);
    return;
  }
  if (confirmReplace && !confirmReplace()) {
    notices_->info(tr("Not opened: the session stays as it was"));
    emit declined();
    emit opened(false);
    return;
  }
  const SessionData& d = *data;
  for (std::size_t i = 0; i < d.clouds.size(); ++i)
    if (loaded->sources[i].sha256 != d.clouds[i].sha256)
      notices_->warning(tr("%1 changed since the session was saved (its SHA-256 differs): the seams may differ from "
                           "the saved ones")
                            .arg(d.clouds[i].path));
  session_->setCamera(d.camera);  // before the clouds: the view takes it when it shows them
  session_->setClouds(loaded->sources, d.clouds.empty() ? nullptr : loaded->cloud);
  Detection det;
  det.config = d.config;
  det.paths = d.paths;
  session_->openDetection(det);
  session_->openCalibration(d.calibration, d.calibration_path);
  session_->openWeldSettings(d.weld);  // after the clouds, which clear the seams' own settings
  session_->setFilePath(recovery ? d.original_path : absolute);
  session_->markSaved();
  opened_original_path_ = d.original_path;
  const bool unsaved = recovery || relocated;  // a relocated cloud is a change the file does not have yet
  if (unsaved) session_->markModified();
  reportLoaded(*loaded);
  notices_->info(tr("Opened the session %1").arg(absolute));
  if (!recovery) emit recentFileUsed(absolute);
  // The re-detection starts before opened(), so that a listener sees it running.
  if (d.detected && session_->hasCloud())
    detection_->redetectOpened(d.config, SavedLines{d.lines, d.deleted, d.next_hand_uid, unsaved});
  emit opened(true);
}

JobGate::Work DocumentJobs::loadWork(const QStringList& paths, const std::vector<double>& scales,
                                     const std::shared_ptr<Loaded>& out) {
  return [paths, scales, out](Progress& progress) {
    std::vector<std::string> files;
    for (const QString& p : paths) files.push_back(QFileInfo(p).absoluteFilePath().toStdString());
    if (files.empty()) return;  // a session without clouds
    std::vector<CloudLoadOptions> options;
    for (double scale : scales) options.push_back(CloudLoadOptions{scale});
    LoadedClouds loaded;
    try {
      loaded = loadClouds(files, options, &progress);
    } catch (const NotInMetresError& e) {
      out->units = QString::fromStdString(e.what());
      return;
    }
    *out->cloud = std::move(loaded.cloud);
    out->warnings = std::move(loaded.warnings);
    for (std::size_t i = 0; i < files.size(); ++i) {
      const QString path = QString::fromStdString(files[i]);
      out->sources.push_back(
          CloudSource{path, QFileInfo(path).size(), fileSha256(path), scales[i] > 0 ? scales[i] : 1});
    }
  };
}

}  // namespace seamline::app
