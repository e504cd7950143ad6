#pragma once
#include <atomic>
#include <functional>
#include <string>

namespace seamline {

// Progress and cancellation for long work. The worker reports and polls;
// the owner (a GUI thread, the CLI) may cancel from another thread.
class Progress {
 public:
  using Callback = std::function<void(double fraction, const std::string& stage)>;

  explicit Progress(Callback callback = {}) : callback_(std::move(callback)) {}

  // fraction in [0, 1]; throws CancelledError once cancel() was called.
  void report(double fraction, const std::string& stage);
  void cancel() { cancelled_.store(true); }
  bool isCancelled() const { return cancelled_.load(); }
  void throwIfCancelled() const;

 private:
  Callback callback_;
  std::atomic<bool> cancelled_{false};
};

// Null-safe helpers so algorithms can take an optional Progress*.
inline void reportProgress(Progress* p, double fraction, const std::string& stage) {
  if (p) p->report(fraction, stage);
}
inline void checkCancelled(const Progress* p) {
  if (p) p->throwIfCancelled();
}

}  // namespace seamline
