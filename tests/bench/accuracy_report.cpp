// Prints the edge accuracy over the test matrix of test_edge_accuracy (and more
// seeds), for the docs and closing notes; with --real-parts, the scenes of real
// parts and sensor artefacts (issue 22). Not a test: it asserts nothing.
#include <algorithm>
#include <cctype>
#include <cstdio>

#include <functional>
#include <string>
#include <vector>

#include "core/cloud_io.h"
#include "core/config.h"
#include "core/errors.h"
#include "edges/edge_pipeline.h"
#include "sim/multi_view.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

namespace {

using namespace seamline;

struct PartScene {
  std::string name, scene;
  std::function<void(SimParams&)> set;
};

// The real parts of issue 22 over three seeds each (or the seeds asked for): the strict score (every
// seam within 1 mm and 1 deg, ends within 10 mm, its kind right, gap within
// 0.5 mm, no extra lines). Sensor artefacts last.
struct SeedRange {
  std::uint64_t first = 101;
  int count = 3;
  std::string only;     // --only TEXT: the scenes whose name holds TEXT
  bool misses = false;  // --misses: a line for each seam of a seed outside the tolerances
  std::string save;     // --save DIR: with --misses, those seeds' clouds (world frame) and truths
};

void realParts(const SeedRange& seeds) {
  // Tables, one row a line:
  // clang-format off
  const std::vector<PartScene> scenes = {
      {"bead 8 mm", "tjoint", [](SimParams& p) { p.weld = WeldKind::Bead; p.weld_size = 0.008; p.distance = 0.7; }},
      {"bead 12 mm", "tjoint", [](SimParams& p) { p.weld = WeldKind::Bead; p.weld_size = 0.012; p.distance = 0.7; }},
      {"tacks 7 mm", "tjoint", [](SimParams& p) { p.weld = WeldKind::Tacks; p.weld_size = 0.007; p.distance = 0.7; }},
      {"fillet weld 18 mm", "tjoint", [](SimParams& p) { p.weld = WeldKind::Fillet; p.weld_size = 0.018; p.distance = 0.7; }},
      {"root radius 12 mm", "tjoint", [](SimParams& p) { p.root_radius = 0.012; p.distance = 0.7; }},
      {"6 mm web, 2 views", "tjoint", [](SimParams& p) { p.plate_thickness = 0.006; p.views = 2; p.azimuth_deg = 0; }},
      {"6 mm web, 2 views at 20 deg", "tjoint", [](SimParams& p) { p.plate_thickness = 0.006; p.views = 2; p.azimuth_deg = 20; }},
      {"butt gap 3 mm (Kinect 0.6 m)", "buttjoint", [](SimParams& p) { p.root_gap = 0.003; p.distance = 0.6; p.azimuth_deg = -20; p.table = false; }},
      {"butt gap 3 mm (D435 0.4 m)", "buttjoint", [](SimParams& p) { p.sensor = SensorKind::D435; p.root_gap = 0.003; p.distance = 0.4; p.table = false; }},
      {"butt gap 2 + high-low 2 (D435)", "buttjoint", [](SimParams& p) { p.sensor = SensorKind::D435; p.root_gap = 0.002; p.high_low = 0.002; p.distance = 0.35; p.table = false; }},
      {"lap 8 mm on a table", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; }},
      {"lap 10 mm", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.010; p.distance = 0.6; p.table = false; }},
      {"bevel 45 deg, 25 mm", "bevel", [](SimParams& p) { p.distance = 0.6; p.elevation_deg = 60; }},
      {"square tube 35 deg + pipe", "tubepipe", [](SimParams& p) { p.turn_deg = 35; p.distance = 0.75; }},
      {"T joint, Kinect steps + 9 px window", "tjoint", [](SimParams& p) { p.disparity_steps = true; p.correlation_window_px = 9; p.distance = 0.7; }},
      {"T joint, Kinect disparity steps", "tjoint", [](SimParams& p) { p.disparity_steps = true; p.distance = 0.7; }},
      {"T joint, bright metal (10 deg cone)", "tjoint", [](SimParams& p) { p.specular_cone_deg = 10; p.distance = 0.7; }},
      {"T joint, D435 grazing holes from 65 deg", "tjoint", [](SimParams& p) { p.sensor = SensorKind::D435; p.grazing_holes_deg = 65; p.distance = 0.5; }},
  };
  // clang-format on
  for (const auto& sc : scenes) {
    if (!seeds.only.empty() && sc.name.find(seeds.only) == std::string::npos) continue;
    int seams = 0, found = 0, typeRight = 0, extra = 0, within = 0;
    double worstAngle = 0, worstPos = 0, worstEnd = 0, worstGap = 0;
    for (std::uint64_t seed = seeds.first; seed < seeds.first + std::uint64_t(seeds.count); ++seed) {
      SimParams sp;
      sp.seed = seed;
      sc.set(sp);
      const sim::MultiViewOutput out = sim::simulateViews(sc.scene, sp);
      edges::EdgeResult r;
      try {
        r = edges::runEdgePipeline(concatenateClouds(out.clouds), EdgeConfig{});
      } catch (const Error& e) {
        std::printf("  %s seed %llu: %s\n", sc.name.c_str(), static_cast<unsigned long long>(seed), e.what());
      }
      const testing::StrictScore score = testing::scoreSeamsStrictly(out.truth, r.lines);
      bool missed = score.extra > 0;
      extra += score.extra;
      for (const auto& m : score.seams) {
        ++seams;
        if (!m.geometry.found) {
          missed = true;
          if (seeds.misses) std::printf("  seed %llu: not found\n", static_cast<unsigned long long>(seed));
          continue;
        }
        ++found;
        typeRight += m.type_right;
        worstAngle = std::max(worstAngle, m.geometry.angle_deg);
        worstPos = std::max(worstPos, m.geometry.position_mm);
        worstEnd = std::max(worstEnd, m.geometry.endpoint_mm);
        worstGap = std::max(worstGap, m.gap_error_mm);
        const bool in = m.geometry.angle_deg < 1 && m.geometry.position_mm < 1 && m.geometry.endpoint_mm < 10 &&
                        m.type_right && m.gap_error_mm < 0.5 && m.lines_on_it == 1;
        within += in;
        missed = missed || !in;
        if (seeds.misses && !in)
          std::printf("  seed %llu: %.2f deg, %.2f mm, ends %.1f mm, gap error %.2f mm, kind %s, %d lines on it\n",
                      static_cast<unsigned long long>(seed), m.geometry.angle_deg, m.geometry.position_mm,
                      m.geometry.endpoint_mm, m.gap_error_mm, m.type_right ? "right" : "wrong", m.lines_on_it);
      }
      if (seeds.misses && score.extra > 0)
        std::printf("  seed %llu: %d extra lines\n", static_cast<unsigned long long>(seed), score.extra);
      if (seeds.misses && missed && !seeds.save.empty()) {
        // The row's name, not the scene's: several rows use one scene.
        std::string name = sc.name;
        for (char& ch : name)
          if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        const std::string base = seeds.save + "/" + name + "_" + std::to_string(seed);
        try {
          saveCloudPcd(concatenateClouds(out.clouds), base + ".pcd");
          sim::writeTruthFile(out.truth, base + ".truth");
        } catch (const Error& e) {
          std::printf("  seed %llu: not saved: %s\n", static_cast<unsigned long long>(seed), e.what());
        }
      }
    }
    std::printf(
        "%-40s %d seams, %d found, %d within all tolerances; worst %.2f deg, %.2f mm, ends %.1f mm, gap error "
        "%.2f mm; kind right %d; extra lines %d\n",
        sc.name.c_str(), seams, found, within, worstAngle, worstPos, worstEnd, worstGap, typeRight, extra);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seamline;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc > 1 && std::string(argv[1]) == "--real-parts") {
    // --seeds N [--first-seed S]: N seeds from S (3 from 101: the docs' table).
    SeedRange seeds;
    for (int k = 2; k < argc; ++k) {
      const std::string key = argv[k];
      const bool hasValue = k + 1 < argc;
      const long long value = hasValue ? std::atoll(argv[k + 1]) : -1;
      if (key == "--misses") {
        seeds.misses = true;
      } else if (key == "--save" && hasValue) {
        seeds.save = argv[++k];
      } else if (key == "--only" && hasValue) {
        seeds.only = argv[++k];
      } else if (key == "--seeds" && value > 0) {
        seeds.count = static_cast<int>(value), ++k;
      } else if (key == "--first-seed" && value >= 0) {
        seeds.first = static_cast<std::uint64_t>(value), ++k;
      } else {
        std::fprintf(stderr,
                     "usage: accuracy_report [--real-parts [--seeds N] [--first-seed S] [--only TEXT] [--misses "
                     "[--save DIR]]]\n");
        return 2;
      }
    }
    realParts(seeds);
    return 0;
  }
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
                std::printf(
                    "  outside tolerance: %s table=%d distance %.1f azimuth %.0f elevation %.0f seed %llu: %s\n", scene,
                    table, distance, azimuth, sp.elevation_deg, static_cast<unsigned long long>(sp.seed),
                    score.describe().c_str());
              worstAngle = std::max(worstAngle, m.angle_deg);
              worstPos = std::max(worstPos, m.position_mm);
              worstEnd = std::max(worstEnd, m.endpoint_mm);
              sumPos += m.position_mm;
            }
          }
    std::printf(
        "%-7s %d scenes, %d visible seams, %d missed; worst direction %.3f deg, position %.2f mm "
        "(mean %.2f), endpoints %.2f mm; extra concave lines %d in all, at most %d per scene\n",
        scene, runs, seams, missed, worstAngle, worstPos, sumPos / std::max(1, seams - missed), worstEnd, extra,
        maxExtra);
  }
  return 0;
}
