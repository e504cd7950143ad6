// Colour-seam extraction speed on a 640x480 RGB-D frame, one core, with the
// per-stage breakdown, and accuracy against the truth. Asserts nothing.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "seam/color_mask.h"
#include "seam/seam_pipeline.h"
#include "seam/smoothing_spline.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

using seamline::testing::distanceToPolyline;

int main() {
  using Clock = std::chrono::steady_clock;
  for (const char* scene : {"butt", "usweep", "tube", "vgroove", "loop"}) {
    seamline::SimParams sp;
    sp.sensor = seamline::SensorKind::D435;
    sp.distance = 0.3;
    sp.elevation_deg = 70;
    sp.seed = 11;
    const auto sim = seamline::sim::simulate(scene, sp);
    const seamline::SeamParams p;  // the thesis' red row
    std::vector<double> times;
    seamline::seam::SeamResult r;
    for (int i = 0; i < 21; ++i) {
      const auto t0 = Clock::now();
      r = seamline::seam::extractSeam(sim.cloud, p);
      times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::sort(times.begin(), times.end());
    double sum2 = 0;
    for (const auto& q : r.path) sum2 += std::pow(distanceToPolyline(q.position, sim.truth.paths[0]), 2);
    std::printf("%-7s 640x480: median %.2f ms (min %.2f) of 21 runs; stages:", scene, times[10], times[0]);
    for (const auto& [name, ms] : r.timings_ms) std::printf(" %s %.2f", name.c_str(), ms);
    std::printf("\n        path rmse %.3f mm, %zu marker points, marker width %.1f mm\n",
                std::sqrt(sum2 / r.path.size()) * 1000, r.counts[1].second, r.marker_width * 1000);

    // The thesis' steps in C++ (mask, sort by one coordinate, spline), same process.
    times.clear();
    double refRmse = 0;
    for (int i = 0; i < 21; ++i) {
      const auto t0 = Clock::now();
      const auto s = seamline::testing::thesisSortedSpline(sim.cloud, p);
      times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      double s2 = 0;
      for (int k = 0; k < 100; ++k)
        s2 += std::pow(distanceToPolyline(s.position(s.t0 + (s.t1 - s.t0) * k / 99.0), sim.truth.paths[0]), 2);
      refRmse = std::sqrt(s2 / 100) * 1000;
    }
    std::sort(times.begin(), times.end());
    std::printf("        thesis steps (sort by y): median %.2f ms, path rmse %.3f mm\n", times[10], refRmse);
  }
  return 0;
}
