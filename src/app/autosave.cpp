#include "app/autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <unistd.h>
#include <cerrno>
#include <csignal>

#include "app/session_file.h"
#include "app/workbench.h"
#include "core/errors.h"

namespace seamline::app {

namespace {
constexpr int kPeriodicMs = 60000;
constexpr int kBurstMs = 2000;  // a pause this long ends a burst of edits

bool processRuns(qint64 pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }
}  // namespace

QString Autosave::folder() {
  // Beside the settings file (~/.config/Seamline/Seamline.conf): ~/.config/Seamline/recovery,
  // not AppConfigLocation's ~/.config/Seamline/Seamline/.
  return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation))
      .filePath(QCoreApplication::organizationName() + "/recovery");
}

QStringList Autosave::orphans() {
  QStringList out;
  const QDir dir(folder());
  for (const QFileInfo& f : dir.entryInfoList({"recovery-*.seamline"}, QDir::Files, QDir::Time)) {
    bool ok = false;
    const qint64 pid = f.completeBaseName().mid(QString("recovery-").size()).toLongLong(&ok);
    if (ok && pid != QCoreApplication::applicationPid() && !processRuns(pid)) out << f.absoluteFilePath();
  }
  return out;
}

Autosave::Autosave(Workbench* workbench, QObject* parent)
    : QObject(parent),
      workbench_(workbench),
      path_(QDir(folder()).filePath(QString("recovery-%1.seamline").arg(QCoreApplication::applicationPid()))) {
  periodic_.setInterval(kPeriodicMs);
  burst_.setInterval(kBurstMs);
  burst_.setSingleShot(true);
  connect(&periodic_, &QTimer::timeout, this, &Autosave::saveNow);
  connect(&burst_, &QTimer::timeout, this, &Autosave::saveNow);
  Session* s = workbench_->session();
  connect(s->undoStack(), &QUndoStack::indexChanged, this, [this] { burst_.start(); });
  connect(s, &Session::calibrationChanged, this, [this] { burst_.start(); });
  // Saved to its file: nothing left to recover.
  connect(s, &Session::modifiedChanged, this, [this](bool modified) {
    if (!modified) QFile::remove(path_);
  });
  periodic_.start();
}

Autosave::~Autosave() { QFile::remove(path_); }

void Autosave::setIntervals(int periodic_ms, int burst_ms) {
  periodic_.setInterval(periodic_ms);
  burst_.setInterval(burst_ms);
}

bool Autosave::saveNow() {
  Session* s = workbench_->session();
  if (!s->hasCloud() || !s->isModified()) return false;
  if (beforeSave) beforeSave();
  try {
    QDir().mkpath(folder());
    writeSessionFile(workbench_->documents()->sessionData(), path_);
  } catch (const Error&) {
    return false;  // a failed autosave must not disturb the work; the next one tries again
  }
  emit saved(path_);
  return true;
}

}  // namespace seamline::app
