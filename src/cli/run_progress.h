#pragma once
// Long work on the command line: progress on stderr and Ctrl+C (docs/cli.md).
//
// One RunProgress per run. It owns the engine's Progress, which the pipelines
// report to and poll; Ctrl+C (SIGINT, also SIGTERM) cancels it, so the work
// stops at its next report, the outputs' temporary files are removed, nothing
// is replaced, and the CLI exits 130 (143 for SIGTERM). Phases without cancel
// points (loading a cloud, the simulator) are marked Interruptible: nothing is
// written yet then, so Ctrl+C ends the process at once. A second Ctrl+C always
// ends it at once; the next run of an output removes the temporary files such
// an end leaves (OutputSet).
//
// Progress goes to stderr, never stdout (other tools parse the summary lines):
// a bar redrawn in place on a terminal, plain lines "seamline-cli: 40% planes"
// otherwise. Work shorter than half a second shows none.
#include <chrono>
#include <string>

#include "core/progress.h"

namespace seamline::cli {

class RunProgress {
 public:
  RunProgress();
  ~RunProgress();
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;

  Progress* progress() { return &progress_; }
  // Throws CancelledError once Ctrl+C was pressed (between phases).
  void checkCancelled() const { progress_.throwIfCancelled(); }
  // A stage without reports of its own, shown as begun (e.g. "loading").
  void stage(const std::string& name) { show(0.0, name); }
  // Clears the bar (before the summary line).
  void finish();

  // While alive, Ctrl+C ends the process at once with 130: for phases that have
  // no cancel points and have written nothing yet.
  class Interruptible {
   public:
    Interruptible();
    ~Interruptible();
    Interruptible(const Interruptible&) = delete;
    Interruptible& operator=(const Interruptible&) = delete;
  };

  // The exit code for a cancelled run: 128 + the signal's number.
  static int cancelledExitCode();

 private:
  void show(double fraction, const std::string& stage);

  Progress progress_;
  bool tty_ = false;
  bool shown_ = false;  // a bar or a line is on the screen
  std::chrono::steady_clock::time_point start_, last_;
  std::chrono::milliseconds quiet_;  // no progress before this much time has passed
  std::string lastStage_;
  int lastTenth_ = -1;
};

}  // namespace seamline::cli
