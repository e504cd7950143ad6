#include "app/jobs/job_gate.h"

#include <QElapsedTimer>
#include <QMetaObject>

#include <atomic>
#include <chrono>
#include <new>

#include "core/errors.h"
#include "core/progress.h"

namespace seamline::app {

namespace {
// Progress reaches the UI at most this often: more would only flood its event queue.
constexpr qint64 kProgressIntervalMs = 40;
}  // namespace

JobGate::JobGate(QObject* parent) : QObject(parent) {
  qRegisterMetaType<JobOutcome>();
  qRegisterMetaType<JobKind>();
}

JobGate::~JobGate() {
  if (progress_) progress_->cancel();
  if (worker_.joinable()) worker_.join();
}

bool JobGate::start(JobKind kind, const QString& title, Work work, Done done) {
  if (busy_) {
    emit refused(kind, title_);
    return false;
  }
  if (worker_.joinable()) worker_.join();
  busy_ = true;
  kind_ = kind;
  title_ = title;
  done_ = std::move(done);
  auto lastReport = std::make_shared<std::atomic<qint64>>(-kProgressIntervalMs);
  auto lastStage = std::make_shared<std::string>();  // touched by the worker only
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  // The callback runs on the worker; it posts to this object's (the UI) thread.
  // A new stage always goes through (the bar says what runs), fractions at most
  // every kProgressIntervalMs.
  progress_ = std::make_shared<Progress>([this, lastReport, lastStage, clock](double f, const std::string& stage) {
    const qint64 now = clock->elapsed();
    if (now - lastReport->load() < kProgressIntervalMs && f < 1.0 && stage == *lastStage) return;
    lastReport->store(now);
    *lastStage = stage;
    const QString s = QString::fromStdString(stage);
    QMetaObject::invokeMethod(
        this,
        [this, f, s] {
          if (busy_) emit progressChanged(f, s);
        },
        Qt::QueuedConnection);
  });
  emit started(kind, title);
  worker_ = std::thread([this, work = std::move(work), progress = progress_, clock] {
    JobOutcome outcome;
    try {
      work(*progress);
    } catch (const CancelledError&) {
      outcome.status = JobOutcome::Status::Cancelled;
    } catch (const Error& e) {
      outcome.status = JobOutcome::Status::Failed;
      outcome.error = QString::fromStdString(e.what());
    } catch (const std::bad_alloc&) {
      outcome.status = JobOutcome::Status::Failed;
      outcome.error = tr("out of memory");
    } catch (const std::exception& e) {
      outcome.status = JobOutcome::Status::Failed;
      outcome.error = QString::fromStdString(e.what());
    }
    outcome.ms = static_cast<double>(clock->nsecsElapsed()) / 1e6;
    QMetaObject::invokeMethod(
        this, [this, outcome] { finish(outcome); }, Qt::QueuedConnection);
  });
  return true;
}

void JobGate::cancel() {
  if (busy_ && progress_) progress_->cancel();
}

void JobGate::finish(const JobOutcome& outcome) {
  if (worker_.joinable()) worker_.join();
  busy_ = false;
  progress_.reset();
  const QString title = title_;
  Done done = std::move(done_);
  done_ = nullptr;
  emit finished(kind_, title, outcome);
  // Last: the callback may start the next job (a re-run that was waiting).
  if (done) done(outcome);
}

}  // namespace seamline::app
