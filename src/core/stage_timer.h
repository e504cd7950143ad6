#pragma once
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace seamline {

// Milliseconds per named stage, in the order the stages ran (for timings_ms).
class StageTimer {
 public:
  StageTimer() : last_(Clock::now()) {}
  void restart() { last_ = Clock::now(); }
  // Records the time since the previous lap (or restart) under `stage`.
  double lap(const std::string& stage) {
    const auto now = Clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    stages_.emplace_back(stage, ms);
    return ms;
  }
  const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }
  double total() const {
    double t = 0;
    for (const auto& s : stages_) t += s.second;
    return t;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_;
  std::vector<std::pair<std::string, double>> stages_;
};

}  // namespace seamline
