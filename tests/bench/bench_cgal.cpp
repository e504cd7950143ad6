// Our whole edge pipeline against CGAL's Efficient RANSAC (Schnabel et al. 2007,
// CGAL's Shape_detection) on the same clouds, same machine, same run: the peer the
// method notes name as the strongest plane detector in Debian. CGAL needs normals
// first (PCA over 12 neighbours, timed apart); its detection stage alone is the bar
// (issue 26: our whole run at least 3x faster than it). Prints medians, ratios,
// the planes found, minor page faults and allocations; asserts nothing
// (docs/benchmarks.md). Both ours and CGAL's are timed from the loaded cloud; the
// first run of ours in this process is printed too (what one CLI run pays).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "alloc_count.h"
#include "bench_scene.h"
#include "core/config.h"
#include "core/heap_setup.h"
#include "edges/edge_pipeline.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
using Points = std::vector<PointWithNormal>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
using Traits = CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, Points, PointMap, NormalMap>;
using Ransac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using CgalPlane = CGAL::Shape_detection::Plane<Traits>;

using seamline::bench::Cost;
using seamline::bench::measure;

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// CGAL's detection with our thresholds where they mean the same (5 mm from the
// plane, the 500-point floor), its clusters joined within two thresholds (CGAL's
// default, 1 % of the bounding box, is 10-15 mm here), CGAL's probability default.
Ransac::Parameters cgalParameters(const seamline::EdgeConfig& cfg) {
  Ransac::Parameters p;
  p.probability = 0.05;
  p.min_points = 500;
  p.epsilon = cfg.planes.distance_threshold;
  p.cluster_epsilon = 2 * cfg.planes.distance_threshold;
  p.normal_threshold = 0.9;  // about 25 deg
  return p;
}

struct Timed {
  double median_ms = 0, first_ms = 0;
  long faults = 0;
  long long allocations = 0;
  std::size_t found = 0;
};

Timed timeOurs(const seamline::PointCloud& cloud, const seamline::EdgeConfig& cfg, int repeats) {
  Timed t;
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    seamline::edges::EdgeResult r;
    const Cost c = measure([&] { r = seamline::edges::runEdgePipeline(cloud, cfg); });
    if (i == 0) t.first_ms = c.ms;
    ms.push_back(c.ms);
    t.faults = c.faults;
    t.allocations = c.allocations;
    t.found = r.planes.size();
  }
  t.median_ms = medianOf(ms);
  return t;
}

void run(int width, int height, int repeats) {
  const auto sim = seamline::bench::benchScene(width, height);
  const seamline::EdgeConfig cfg;
  const Timed ours = timeOurs(sim.cloud, cfg, repeats);
  std::printf(
      "  ours (whole pipeline): median %.1f ms of %d, first run %.1f ms; %zu planes; %ld page faults, %lld "
      "allocations a run\n",
      ours.median_ms, repeats, ours.first_ms, ours.found, ours.faults, ours.allocations);

  Points points;
  points.reserve(sim.cloud.size());
  for (const auto& q : sim.cloud.points)
    if (seamline::isFinite(q)) points.emplace_back(Kernel::Point_3(q.x(), q.y(), q.z()), Kernel::Vector_3(0, 0, 0));
  const Cost normals = measure([&] {
    CGAL::pca_estimate_normals<CGAL::Sequential_tag>(points, 12,
                                                     CGAL::parameters::point_map(PointMap()).normal_map(NormalMap()));
  });
  std::vector<double> detect;
  Cost last;
  std::size_t planes = 0;
  for (int i = 0; i < std::max(3, repeats / 2); ++i) {
    Ransac ransac;
    ransac.set_input(points);
    ransac.add_shape_factory<CgalPlane>();
    last = measure([&] { ransac.detect(cgalParameters(cfg)); });
    detect.push_back(last.ms);
    planes = ransac.shapes().size();
  }
  const double detect_ms = medianOf(detect);
  std::printf(
      "  CGAL normals (PCA, k = 12, one core): %.0f ms; Efficient RANSAC detection: median %.0f ms of %zu, "
      "%zu planes; %ld page faults, %lld allocations a detection\n",
      normals.ms, detect_ms, detect.size(), planes, last.faults, last.allocations);
  std::printf("  ratio CGAL detection / ours: %.1fx (first run of ours: %.1fx); normals + detection / ours: %.1fx\n",
              detect_ms / ours.median_ms, detect_ms / ours.first_ms, (normals.ms + detect_ms) / ours.median_ms);
}

}  // namespace

int main(int argc, char** argv) {
  seamline::setUpHeap();
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("bench_cgal: our edge pipeline against CGAL %s's Efficient RANSAC, same process\n", CGAL_VERSION_STR);
  run(640, 480, quick ? 3 : 7);
  run(1280, 1024, quick ? 3 : 5);
  return 0;
}
