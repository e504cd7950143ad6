#pragma once
// Engine work off the UI thread, one job at a time: the gate refuses a job while
// another runs, reports progress (throttled, on the UI thread) and the outcome of
// every job in one place, and a job can be cancelled. Jobs are told apart by
// their kind, never by their (translated) title. The engine's Progress object is
// the bridge: the worker reports and polls it, the UI cancels it.
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <thread>

namespace seamline {
class Progress;
}

namespace seamline::app {

enum class JobKind {
  OpenClouds,
  OpenSession,
  Detect,
  Rerun,
  ColourSeam,
  Calibration,
  HandEye,
  MergeFrames,
  MergeViews,
  Clearance
};

struct JobOutcome {
  enum class Status { Done, Failed, Cancelled };
  Status status = Status::Done;
  QString error;  // the engine's message when Failed
  double ms = 0;  // wall time of the work
  bool ok() const { return status == Status::Done; }
};

class JobGate : public QObject {
  Q_OBJECT
 public:
  explicit JobGate(QObject* parent = nullptr);
  ~JobGate() override;  // cancels and joins a running job (its completion is dropped)

  using Work = std::function<void(Progress&)>;
  using Done = std::function<void(const JobOutcome&)>;

  // Starts `work` on a worker thread. While another job runs it starts nothing,
  // emits refused() and returns false. `done` runs on the UI thread after the
  // worker finished, after finished().
  bool start(JobKind kind, const QString& title, Work work, Done done);
  bool busy() const { return busy_; }
  // The running job (meaningful while busy).
  JobKind kind() const { return kind_; }
  QString title() const { return title_; }
  void cancel();

 signals:
  void started(seamline::app::JobKind kind, const QString& title);
  void progressChanged(double fraction, const QString& stage);
  void finished(seamline::app::JobKind kind, const QString& title, const seamline::app::JobOutcome& outcome);
  // A job asked for while `busy_title` runs: nothing was started.
  void refused(seamline::app::JobKind kind, const QString& busy_title);

 private:
  void finish(const JobOutcome& outcome);

  std::thread worker_;
  std::shared_ptr<Progress> progress_;
  Done done_;
  QString title_;
  JobKind kind_ = JobKind::OpenClouds;
  bool busy_ = false;
};

}  // namespace seamline::app

Q_DECLARE_METATYPE(seamline::app::JobOutcome)
Q_DECLARE_METATYPE(seamline::app::JobKind)
