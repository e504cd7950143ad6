#pragma once
// When to hand out each frame of a source that returns frames at once (the
// simulator, a recording): a recording at its recorded pace, from the frames'
// timestamps; anything else every 1/fps. A real sensor's grab waits for its
// frame anyway, so its frames are due at once.
#include <chrono>
#include <cstdint>

namespace seamline::capture {

class FramePacer {
 public:
  using Clock = std::chrono::steady_clock;
  // The longest wait between two recorded frames: a recording paused for minutes
  // plays on after this (the workbench calls a source silent for 2 s lost).
  static constexpr std::chrono::microseconds kMaxStep{1000000};

  // period: the step where no timestamp tells it (1 / the mode's fps; zero: none).
  // by_timestamps: the frames' timestamps are recorded times to replay.
  FramePacer(std::chrono::microseconds period, bool by_timestamps) : period_(period), by_timestamps_(by_timestamps) {}

  // The next frame is the first (due at once).
  void restart() { first_ = true; }

  // When the frame with `timestamp_us`, grabbed at `now`, is due: the previous
  // frame's due time plus the step (the timestamps' difference when they
  // increase, capped at kMaxStep; else the period), but never before `now`, so a
  // source that fell behind plays on from now instead of rushing to catch up.
  Clock::time_point due(std::uint64_t timestamp_us, Clock::time_point now);

 private:
  std::chrono::microseconds period_;
  bool by_timestamps_;
  bool first_ = true;
  std::uint64_t last_timestamp_ = 0;
  Clock::time_point last_due_{};
};

}  // namespace seamline::capture
