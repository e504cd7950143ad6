// Prints the edge accuracy over the test matrix of test_edge_accuracy (and more
// seeds), for the docs and closing notes. Not a test: it asserts nothing.
#include <algorithm>
#include <cstdio>

#include "core/config.h"
#include "edges/edge_pipeline.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

int main() {
  using namespace seamline;
  for (const char* scene : {"tjoint", "corner"}) {
    double worstAngle = 0, worstPos = 0, worstEnd = 0, sumPos = 0;
    int seams = 0, missed = 0, extra = 0, maxExtra = 0, runs = 0;
    for (bool table : {true, false})
      for (double distance : {0.6, 0.7, 0.8, 0.9})
        for (double azimuth : {-15.0, 0.0, 15.0})
          for (std::uint64_t seed : {1u, 2u}) {
            SimParams sp;
            sp.distance = distance;
            sp.azimuth_deg = azimuth;
            sp.elevation_deg = 50 + 10 * (seed % 2);
            sp.table = table;
            sp.seed = seed * 100 + static_cast<std::uint64_t>(distance * 10);
            const auto sim = sim::simulate(scene, sp);
            const auto r = edges::runEdgePipeline(sim.cloud, EdgeConfig{});
            const auto score = testing::scoreEdges(sim.truth, r.lines);
            ++runs;
            extra += score.extra_concave;
            maxExtra = std::max(maxExtra, score.extra_concave);
            for (const auto& m : score.seams) {
              ++seams;
              if (!m.found) {
                ++missed;
                continue;
              }
              if (m.angle_deg > 0.5 || m.position_mm > 1.0 || m.endpoint_mm > 5.0)
                std::printf("  outside tolerance: %s table=%d distance %.1f azimuth %.0f elevation %.0f seed %llu: %s\n",
                            scene, table, distance, azimuth, sp.elevation_deg,
                            static_cast<unsigned long long>(sp.seed), score.describe().c_str());
              worstAngle = std::max(worstAngle, m.angle_deg);
              worstPos = std::max(worstPos, m.position_mm);
              worstEnd = std::max(worstEnd, m.endpoint_mm);
              sumPos += m.position_mm;
            }
          }
    std::printf("%-7s %d scenes, %d visible seams, %d missed; worst direction %.3f deg, position %.2f mm "
                "(mean %.2f), endpoints %.2f mm; extra concave lines %d in all, at most %d per scene\n",
                scene, runs, seams, missed, worstAngle, worstPos, sumPos / std::max(1, seams - missed), worstEnd,
                extra, maxExtra);
  }
  return 0;
}
