// Edge pipeline speed against the literal PCL reference and against what a PCL
// user writes (the same loop after a pcl::VoxelGrid), same machine, same run.
// Prints ratios, the stage split, minor page faults and allocations per run,
// and the re-run time from the lines stage; asserts nothing (docs/benchmarks.md).
#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <new>
#include <string>
#include <vector>

#include "alloc_count.h"
#include "bench_scene.h"
#include "core/config.h"
#include "core/heap_setup.h"
#include "edges/edge_pipeline.h"
#include "edges/intersection_lines.h"
#include "edges/plane_merge.h"
#include "reference_pipeline.h"
#include "support/seam_match.h"

namespace {

using seamline::bench::Cost;
using seamline::bench::measure;

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void printScore(const char* who, const seamline::testing::SceneScore& s) {
  std::printf("    %-9s %s\n", who, s.describe().c_str());
}

std::vector<seamline::edges::EdgeLine> linesOf(const seamline::PointCloud& cloud,
                                               const seamline::edges::EdgeResult& ours,
                                               std::vector<seamline::edges::Plane> planes,
                                               const seamline::EdgeConfig& cfg) {
  // The same line stage as ours, with the derived values ours used.
  seamline::edges::orientPlanes(*ours.rerun->grid, planes, ours.viewpoint, 2 * ours.derived.near_distance);
  seamline::AdjacencyParams adj = cfg.adjacency;
  adj.near_distance = ours.derived.near_distance;
  adj.min_points = ours.derived.min_points;
  seamline::LineParams lp = cfg.lines;
  lp.max_gap = ours.derived.max_gap;
  auto lines = seamline::edges::findLines(cloud, *ours.rerun->grid, planes, adj, lp);
  return seamline::edges::suppressDuplicateLines(lines, lp);
}

void run(int width, int height, int repeats, bool withReference) {
  const auto sim = seamline::bench::benchScene(width, height);
  const seamline::EdgeConfig cfg;

  std::vector<double> times, faults, allocations, bytes;
  std::map<std::string, std::vector<double>> stages;
  seamline::edges::EdgeResult ours;
  for (int i = 0; i < repeats; ++i) {
    ours = {};  // the previous result's memory goes back to the allocator first, as in a CLI run
    const Cost c = measure([&] { ours = seamline::edges::runEdgePipeline(sim.cloud, cfg); });
    times.push_back(c.ms);
    faults.push_back(double(c.faults));
    allocations.push_back(double(c.allocations));
    bytes.push_back(double(c.bytes));
    for (const auto& [name, ms] : ours.timings_ms) stages[name].push_back(ms);
  }
  const double median = medianOf(times);
  std::printf("  ours:      median %.1f ms of %d runs (min %.1f)\n", median, repeats,
              *std::min_element(times.begin(), times.end()));
  std::printf("  stages (median ms):");
  for (const auto& [name, ms] : ours.timings_ms) std::printf(" %s %.1f", name.c_str(), medianOf(stages[name]));
  std::printf("\n  first run's stages (ms):");
  for (const auto& [name, ms] : ours.timings_ms) std::printf(" %s %.1f", name.c_str(), stages[name].front());
  std::printf("\n  per run: %.0f minor page faults, %.0f allocations (%.1f MiB); first run %.1f ms, %.0f page faults\n",
              medianOf(faults), medianOf(allocations), medianOf(bytes) / (1 << 20), times.front(), faults.front());
  std::printf("  %s\n", seamline::testing::scoreEdges(sim.truth, ours.lines).describe().c_str());

  // A re-run from the lines stage, on a copy of the result as the workbench makes it.
  {
    seamline::EdgeConfig changed = cfg;
    changed.lines.min_length = 0.025;
    std::vector<double> rerun, rerunFaults, rerunAllocs;
    for (int i = 0; i < 30; ++i) {
      const Cost c = measure([&] {
        seamline::edges::EdgeResult copy = ours;
        seamline::edges::rerunEdgePipeline(sim.cloud, changed, seamline::EdgeStage::Lines, copy);
      });
      rerun.push_back(c.ms);
      rerunFaults.push_back(double(c.faults));
      rerunAllocs.push_back(double(c.allocations));
    }
    std::printf("  re-run from the lines stage: median %.2f ms of 30 (%.0f page faults, %.0f allocations)\n",
                medianOf(rerun), medianOf(rerunFaults), medianOf(rerunAllocs));
    std::printf("  re-run data held: %.1f MiB (the kept points' list and the voxel grid)\n",
                double(seamline::edges::rerunDataBytes(ours)) / (1 << 20));
  }
  if (!withReference) return;

  seamline::bench::ReferenceParams rp;
  std::vector<seamline::edges::Plane> refPlanes;
  const Cost ref = measure(
      [&] { refPlanes = seamline::bench::referencePlanes(sim.cloud, rp, *ours.rerun->grid, *ours.rerun->kept); });
  std::printf(
      "  literal PCL loop: %.1f ms for %zu planes (SACSegmentation 1000 it + SOR k=50 per plane), %ld page faults\n",
      ref.ms, refPlanes.size(), ref.faults);
  printScore("literal", seamline::testing::scoreEdges(sim.truth, linesOf(sim.cloud, ours, refPlanes, cfg)));

  double userMs = 0;
  const double leaf = ours.derived.voxel_size;
  const auto userPlanes =
      seamline::bench::pclUserPlanes(sim.cloud, rp, leaf, *ours.rerun->grid, *ours.rerun->kept, &userMs);
  std::printf("  PCL user:  %.1f ms for %zu planes (pcl::VoxelGrid %.0f mm, then the same loop)\n", userMs,
              userPlanes.size(), leaf * 1000);
  printScore("PCL user", seamline::testing::scoreEdges(sim.truth, linesOf(sim.cloud, ours, userPlanes, cfg)));
  std::printf(
      "  ratio literal / ours: %.1fx   PCL user / ours: %.1fx   (planes only for the references; ours is the whole "
      "pipeline)\n",
      ref.ms / median, userMs / median);
  // What one CLI run pays: ours' first run of this cloud (the process's first at 640x480).
  std::printf("  against our first run (%.1f ms): literal %.1fx   PCL user %.1fx\n", times.front(),
              ref.ms / times.front(), userMs / times.front());
}

}  // namespace

int main(int argc, char** argv) {
  // As seamline-cli does; --no-huge-pages shows what the huge pages are worth.
  seamline::HeapSetup heap;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--no-huge-pages") heap.huge_page_bytes = 0;
  std::printf("heap: freed memory kept, huge pages %s\n", seamline::setUpHeap(heap) ? "advised" : "not used");
  bool quick = false;
  for (int i = 1; i < argc; ++i) quick = quick || std::string(argv[i]) == "--quick";
  // --profile: ours alone, many times at 640x480, for a sampling profiler.
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--profile") {
      run(640, 480, 200, false);
      return 0;
    }
  run(640, 480, quick ? 3 : 7, !quick);
  run(1280, 1024, quick ? 3 : 5, !quick);
  return 0;
}
