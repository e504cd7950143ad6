#pragma once
// A recording of the simulated sensor written for a test (the capture engine's
// and the capture dialog's playback tests): `frames` frames of `scene` at the
// given size; with `step_us`, timestamps `first_us` + k * `step_us` (a chosen
// rate) instead of the source's own. Returns the frames as recorded, empty when
// the source failed to give one.
#include <cstdint>
#include <string>
#include <vector>

#include "capture/playback/recording.h"
#include "capture/sim/sim_source.h"

namespace seamline::testing {

struct SimRecording {
  std::string scene = "box";
  int width = 64, height = 48;
  int frames = 3;
  std::uint64_t first_us = 1000000, step_us = 0;  // 0: the source's timestamps
};

inline std::vector<capture::RgbdFrame> recordSim(const std::string& dir, const SimRecording& r) {
  SimParams p;
  p.width = r.width;
  p.height = r.height;
  capture::SimSource source(p);
  source.open(r.scene);
  source.start();
  capture::Recorder rec(dir);
  std::vector<capture::RgbdFrame> frames(static_cast<std::size_t>(r.frames));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (!source.grab(frames[k]).ok) return {};
    if (r.step_us > 0) frames[k].timestamp_us = r.first_us + k * r.step_us;
    rec.write(frames[k]);
  }
  return frames;
}

}  // namespace seamline::testing
