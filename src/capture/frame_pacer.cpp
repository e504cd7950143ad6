#include "capture/frame_pacer.h"

#include <algorithm>

namespace seamline::capture {

FramePacer::Clock::time_point FramePacer::due(std::uint64_t timestamp_us, Clock::time_point now) {
  Clock::time_point due = now;
  if (!first_) {
    std::chrono::microseconds step = period_;
    if (by_timestamps_ && timestamp_us > last_timestamp_)
      step = std::min(std::chrono::microseconds(static_cast<long long>(timestamp_us - last_timestamp_)), kMaxStep);
    due = std::max(last_due_ + step, now);
  }
  first_ = false;
  last_timestamp_ = timestamp_us;
  last_due_ = due;
  return due;
}

}  // namespace seamline::capture
