#include "cli/run_progress.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <unistd.h>

namespace seamline::cli {

namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kQuietFor = std::chrono::milliseconds(500);  // short work shows no progress
constexpr auto kRedrawEvery = std::chrono::milliseconds(100);
constexpr int kBarWidth = 30;

// What the signal handler may touch: lock-free atomics only.
std::atomic<Progress*> g_progress{nullptr};
std::atomic<int> g_interruptible{0};
std::atomic<int> g_signal{0};
static_assert(std::atomic<Progress*>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the Ctrl+C handler needs lock-free atomics");

void writeStderr(const char* text) {
  // write(2) is async-signal-safe; stdio is not.
  const ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

extern "C" void onInterrupt(int sig) {
  const int before = g_signal.exchange(sig);
  if (before != 0 || g_interruptible.load() > 0) {
    // Nothing to clean up in an interruptible phase; a second Ctrl+C is a user
    // who does not want to wait for the next cancel point.
    writeStderr("\nseamline-cli: cancelled; no output was changed\n");
    _exit(128 + sig);
  }
  if (Progress* p = g_progress.load()) p->cancel();
}

// SEAMLINE_PROGRESS_QUIET_MS, when it is a number of milliseconds (0 to an
// hour), replaces the half second: scripts and tests that want every stage's
// progress, however fast the machine, set it to 0.
std::chrono::milliseconds quietPeriod() {
  const char* text = std::getenv("SEAMLINE_PROGRESS_QUIET_MS");
  if (text == nullptr || *text == '\0') return kQuietFor;
  char* end = nullptr;
  const long ms = std::strtol(text, &end, 10);
  if (*end != '\0' || ms < 0 || ms > 3600000) return kQuietFor;
  return std::chrono::milliseconds(ms);
}

void install(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

RunProgress::RunProgress()
    : progress_([this](double f, const std::string& s) { show(f, s); }),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(Clock::now()),
      last_(start_ - kRedrawEvery),
      quiet_(quietPeriod()) {
  g_signal.store(0);
  g_progress.store(&progress_);
  install(onInterrupt);
}

RunProgress::~RunProgress() {
  install(SIG_DFL);
  g_progress.store(nullptr);
  finish();
}

void RunProgress::show(double fraction, const std::string& stage) {
  const auto now = Clock::now();
  if (now - start_ < quiet_) return;
  const int percent = static_cast<int>(std::floor(fraction * 100));
  if (tty_) {
    if (now - last_ < kRedrawEvery && stage == lastStage_ && fraction < 1.0) return;
    const int filled = std::min(kBarWidth, percent * kBarWidth / 100);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kBarWidth, '.');
    std::fprintf(stderr, "\r\033[K[%s] %3d%% %s", bar.c_str(), percent, stage.c_str());
    std::fflush(stderr);
  } else {
    // A line when the stage changes or another tenth is done: a log stays short.
    const int tenth = percent / 10;
    if (stage == lastStage_ && tenth == lastTenth_) return;
    std::fprintf(stderr, "seamline-cli: %d%% %s\n", percent, stage.c_str());
    lastTenth_ = tenth;
  }
  shown_ = true;
  last_ = now;
  lastStage_ = stage;
}

void RunProgress::finish() {
  if (shown_ && tty_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  shown_ = false;
}

int RunProgress::cancelledExitCode() {
  const int sig = g_signal.load();
  return 128 + (sig != 0 ? sig : SIGINT);
}

RunProgress::Interruptible::Interruptible() {
  g_interruptible.fetch_add(1);
  // A Ctrl+C that came just before has no cancel point left to wait for.
  if (g_signal.load() != 0) {
    writeStderr("seamline-cli: cancelled; no output was changed\n");
    _exit(RunProgress::cancelledExitCode());
  }
}

RunProgress::Interruptible::~Interruptible() { g_interruptible.fetch_sub(1); }

}  // namespace seamline::cli
