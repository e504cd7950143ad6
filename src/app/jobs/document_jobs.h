#pragma once
// The document's files: clouds opened (the command line's loading policy:
// metres or a confirmed scale, overlap warnings), sessions opened, saved and
// restored from a recovery file. Loading is a job of the gate; the new document
// replaces the session only once it has loaded, and only when the window's
// question (save the unsaved changes?) lets it: a file that cannot be read never
// costs the operator the session.
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

#include "app/session_file.h"

namespace seamline {
class Progress;
}

namespace seamline::app {

class DetectionJobs;
class JobGate;
class Notices;
class Session;

class DocumentJobs : public QObject {
  Q_OBJECT
 public:
  DocumentJobs(Session* session, JobGate* gate, Notices* notices, DetectionJobs* detection, QObject* parent = nullptr);

  // Asked after a new document has loaded, before it replaces the session (the
  // window's "save the changes?"); false keeps the session. Unset: always replace.
  std::function<bool()> confirmReplace;
  // A cloud that looks like millimetres: its reason; true opens it scaled by
  // 0.001 (what --scale 0.001 does on the command line). Unset: refused.
  std::function<bool(const QString& why)> confirmScale;
  // A cloud of a session that is not where the session says: the file the
  // operator picks instead, or empty. Unset: the session does not open.
  std::function<QString(const QString& missing)> locateCloud;

  // The session as its file holds it (for Save and the autosave).
  SessionData sessionData() const;
  // A session opened from a recovery file: the path of the session it was
  // autosaved from (empty for an unsaved one).
  QString openedOriginalPath() const { return opened_original_path_; }

 public slots:
  // Loads and concatenates the clouds (PCD, PLY, XYZ). On success they replace
  // the document; on failure the session is unchanged and an error is shown.
  // `scale`: the coordinates multiplied first (0: the cloud must be in metres).
  void openClouds(const QStringList& paths, double scale = 0);
  // A .seamline file: clouds, config, calibration, camera; re-detects when the
  // session had a detection and puts back its lines. `recovery`: a recovery
  // file; the session then stands for the file it was autosaved from (or an
  // unsaved one) and is marked unsaved.
  void openSession(const QString& path, bool recovery = false);
  // True when written.
  bool saveSession(const QString& path);

 signals:
  // A document opened (ok) or not; a session's re-detection has started by then.
  void opened(bool ok);
  // It had loaded, but confirmReplace kept the session (opened(false) follows).
  void declined();
  void recentFileUsed(const QString& path);

 private:
  struct Loaded;
  // The job's work: the clouds by the loading policy, and their hashes.
  // scales: one per path, the factor its coordinates are multiplied by (0: none,
  // and the cloud must look like metres).
  static std::function<void(Progress&)> loadWork(const QStringList& paths, const std::vector<double>& scales,
                                                 const std::shared_ptr<Loaded>& out);
  void cloudsLoaded(const QStringList& paths, const std::shared_ptr<Loaded>& loaded, double ms);
  void sessionLoaded(const QString& absolute, const std::shared_ptr<SessionData>& data,
                     const std::shared_ptr<Loaded>& loaded, bool recovery, bool relocated);
  bool locateMissing(SessionData& data);
  void reportLoaded(const Loaded& loaded);

  Session* session_;
  JobGate* gate_;
  Notices* notices_;
  DetectionJobs* detection_;
  QString opened_original_path_;
};

}  // namespace seamline::app
