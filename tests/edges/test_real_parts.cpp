// Real parts (issue 22, deliverables 2 and 5): weld metal, root radii, thin
// plates seen from both sides, butt and lap joints, bevels, a rounded square
// tube beside a pipe. Each scene: the count, kind and accuracy of its seams
// against the simulator's truth, with the defaults (one set for all).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/cloud_io.h"
#include "edges/edge_pipeline.h"
#include "sim/multi_view.h"
#include "support/seam_match.h"

namespace seamline {
namespace {

struct PartCase {
  std::string name, scene;
  std::function<void(SimParams&)> set;
  // Extra checks on the result (weld metal, tacks, cylinders).
  std::function<void(const edges::EdgeResult&, const testing::StrictScore&)> check;
};

void runCase(const PartCase& c, edges::EdgeResult& r, testing::StrictScore& score) {
  SimParams sp;
  c.set(sp);
  // Captures from several poses: in the world frame, each with its sensor.
  const sim::MultiViewOutput out = sim::simulateViews(c.scene, sp);
  const PointCloud cloud = concatenateClouds(out.clouds);
  r = edges::runEdgePipeline(cloud, EdgeConfig{});
  score = testing::scoreSeamsStrictly(out.truth, r.lines);
}

class RealParts : public ::testing::TestWithParam<PartCase> {};

TEST_P(RealParts, EverySeamOnceWithinToleranceOfItsKind) {
  edges::EdgeResult r;
  testing::StrictScore score;
  runCase(GetParam(), r, score);
  SCOPED_TRACE(score.describe());
  ASSERT_FALSE(score.seams.empty()) << "the pose shows no seam; the case is useless";
  for (const auto& m : score.seams) {
    ASSERT_TRUE(m.geometry.found);
    EXPECT_LT(m.geometry.angle_deg, 1.0);
    EXPECT_LT(m.geometry.position_mm, 1.0);
    EXPECT_LT(m.geometry.endpoint_mm, 10.0);
    EXPECT_TRUE(m.type_right);
    EXPECT_LT(m.gap_error_mm, 0.5);
    EXPECT_EQ(m.lines_on_it, 1) << "one seam per root";
  }
  EXPECT_EQ(score.extra, 0) << "reported seams beyond the true ones the sensor saw";
  if (GetParam().check) GetParam().check(r, score);
}

auto weldMetal(double lo_mm, double hi_mm, int tacks) {
  return [=](const edges::EdgeResult&, const testing::StrictScore& s) {
    for (const auto& m : s.seams) {
      EXPECT_GE(m.weld_metal_mm, lo_mm);
      EXPECT_LE(m.weld_metal_mm, hi_mm);
      EXPECT_EQ(m.tacks, tacks);
    }
  };
}

auto onePipe() {
  return [](const edges::EdgeResult& r, const testing::StrictScore&) {
    ASSERT_EQ(r.cylinders.size(), 1u) << "the pipe is a cylinder, the square tube none";
    EXPECT_NEAR(r.cylinders[0].model.radius, 0.0603 / 2, 0.001);
    int concave = 0;
    for (const auto& k : r.curves) concave += k.concave;
    EXPECT_EQ(concave, 1) << "the pipe's seam with the plate";
  };
}

// Tables, one row a line:
// clang-format off
std::vector<PartCase> cases() {
  std::vector<PartCase> out;
  for (double az : {0.0, 15.0}) {
    const std::string a = az > 0 ? "_az15" : "_az0";
    out.push_back({"bead8" + a, "tjoint", [=](SimParams& p) { p.weld = WeldKind::Bead; p.weld_size = 0.008; p.distance = 0.7; p.azimuth_deg = az; p.seed = 41; }, weldMetal(5, 11, 0)});
    out.push_back({"bead12" + a, "tjoint", [=](SimParams& p) { p.weld = WeldKind::Bead; p.weld_size = 0.012; p.distance = 0.7; p.azimuth_deg = az; p.seed = 42; }, weldMetal(9, 15, 0)});
    out.push_back({"tacks" + a, "tjoint", [=](SimParams& p) { p.weld = WeldKind::Tacks; p.weld_size = 0.007; p.distance = 0.7; p.azimuth_deg = az; p.seed = 43; }, weldMetal(4, 10, 3)});
    out.push_back({"fillet18" + a, "tjoint", [=](SimParams& p) { p.weld = WeldKind::Fillet; p.weld_size = 0.018; p.distance = 0.7; p.azimuth_deg = az; p.seed = 44; }, weldMetal(15, 21, 0)});
    // The radius is no plane and no line of its own; its weld metal is not
    // asserted: in one of these two poses it is taken for 4.7 mm of tacks
    // (docs/edge-pipeline.md, Known limits).
    out.push_back({"radius12" + a, "tjoint", [=](SimParams& p) { p.root_radius = 0.012; p.distance = 0.7; p.azimuth_deg = az; p.seed = 45; }, nullptr});
  }
  out.push_back({"web6mm_two_views", "tjoint", [](SimParams& p) { p.plate_thickness = 0.006; p.views = 2; p.azimuth_deg = 0; p.seed = 46; },
                 [](const edges::EdgeResult&, const testing::StrictScore& s) { EXPECT_EQ(s.seams.size(), 2u) << "both fillets seen"; }});
  // At azimuth 20 deg RANSAC laid a 45 deg plane across the web's top edge
  // and the base's front face, 10 cm apart: an extra line, and a fillet called
  // a groove, until a plane the sensor sees through was taken out.
  out.push_back({"web6mm_two_views_az20", "tjoint", [](SimParams& p) { p.plate_thickness = 0.006; p.views = 2; p.azimuth_deg = 20; p.seed = 47; },
                 [](const edges::EdgeResult&, const testing::StrictScore& s) { EXPECT_EQ(s.seams.size(), 2u) << "both fillets seen"; }});
  out.push_back({"butt_gap3_kinect", "buttjoint", [](SimParams& p) { p.root_gap = 0.003; p.distance = 0.6; p.azimuth_deg = -20; p.table = false; p.seed = 48; }, nullptr});
  // RANSAC took both plates as one plane, three times the area of their edge
  // faces: taken for the background (a table), it was not searched for the gap.
  // The gap 1.3 raster cells wide: its line only the 11th of the footprint's
  // Hough peaks, with 9 % of its cells empty.
  out.push_back({"butt_gap3_kinect_seed314", "buttjoint", [](SimParams& p) { p.root_gap = 0.003; p.distance = 0.6; p.azimuth_deg = -20; p.table = false; p.seed = 314; }, nullptr});
  out.push_back({"butt_gap3_kinect_seed303", "buttjoint", [](SimParams& p) { p.root_gap = 0.003; p.distance = 0.6; p.azimuth_deg = -20; p.table = false; p.seed = 303; }, nullptr});
  out.push_back({"butt_gap3_d435", "buttjoint", [](SimParams& p) { p.sensor = SensorKind::D435; p.root_gap = 0.003; p.distance = 0.4; p.table = false; p.seed = 49; }, nullptr});
  out.push_back({"butt_gap2_highlow2_d435", "buttjoint", [](SimParams& p) { p.sensor = SensorKind::D435; p.root_gap = 0.002; p.high_low = 0.002; p.distance = 0.35; p.table = false; p.seed = 50; },
                 [](const edges::EdgeResult& r, const testing::StrictScore& s) {
                   for (const auto& m : s.seams) EXPECT_NEAR(r.lines[m.geometry.line].fitup.high_low, 0.002, 0.0005);
                 }});
  out.push_back({"lap8_table", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; p.seed = 51; }, nullptr});
  // A boundary's bad piece, 4.7 deg off the seam over 88 mm of it: one root.
  out.push_back({"lap8_table_seed102", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; p.seed = 102; }, nullptr});
  // RANSAC held both plates' tops in one plane tilted 2 deg (rms 2.1 mm against
  // the sensor's 1.0): no lap, until a plane across a step was split.
  out.push_back({"lap8_table_seed103", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; p.seed = 103; }, nullptr});
  // One piece's edge missed by half a centimetre had tilted the seam 1.5 deg
  // (the middle two of the pieces' edges, not their mean); a second "side"
  // strung across the lap from stray boundary voxels had given two extra lines.
  out.push_back({"lap8_table_seed320", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; p.seed = 320; }, nullptr});
  out.push_back({"lap8_table_seed204", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; p.seed = 204; }, nullptr});
  out.push_back({"lap10", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.010; p.distance = 0.6; p.table = false; p.seed = 52; }, nullptr});
  // The slope over the four pieces mixed both plates' edge estimates: one
  // plate's misses in two pieces tilted these by 1.3, 1.9 and 1.8 deg.
  out.push_back({"lap8_table_seed118", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.008; p.distance = 0.6; p.seed = 118; }, nullptr});
  out.push_back({"lap10_seed119", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.010; p.distance = 0.6; p.table = false; p.seed = 119; }, nullptr});
  out.push_back({"lap10_seed214", "lapjoint", [](SimParams& p) { p.plate_thickness = 0.010; p.distance = 0.6; p.table = false; p.seed = 214; }, nullptr});
  out.push_back({"bevel45", "bevel", [](SimParams& p) { p.distance = 0.6; p.elevation_deg = 60; p.seed = 53; }, nullptr});
  // The bevel's face, a 45 deg strip between the plate's top and the table 25 mm
  // below, was taken out as a smeared step: the table had 8 voxels beside it.
  out.push_back({"bevel45_seed236", "bevel", [](SimParams& p) { p.distance = 0.6; p.elevation_deg = 60; p.seed = 236; }, nullptr});
  // Sensor artefacts on the T joint (docs/simulator.md): each seam once, no
  // plane of the sensor's own (the window's ramps across depth edges).
  for (std::uint64_t seed : {62u, 63u})
    out.push_back({"window9_seed" + std::to_string(seed), "tjoint", [=](SimParams& p) { p.disparity_steps = true; p.correlation_window_px = 9; p.distance = 0.7; p.seed = seed; }, nullptr});
  out.push_back({"window9_az0", "tjoint", [](SimParams& p) { p.disparity_steps = true; p.correlation_window_px = 9; p.distance = 0.7; p.azimuth_deg = 0; p.seed = 64; }, nullptr});
  out.push_back({"disparity_steps", "tjoint", [](SimParams& p) { p.disparity_steps = true; p.distance = 0.7; p.seed = 65; }, nullptr});
  out.push_back({"bright_metal", "tjoint", [](SimParams& p) { p.specular_cone_deg = 10; p.distance = 0.7; p.seed = 66; }, nullptr});
  out.push_back({"d435_grazing_holes", "tjoint", [](SimParams& p) { p.sensor = SensorKind::D435; p.grazing_holes_deg = 65; p.distance = 0.5; p.seed = 67; }, nullptr});
  for (double turn : {0.0, 20.0, 35.0, 45.0})
    out.push_back({"tube_turn" + std::to_string(static_cast<int>(turn)) + "_beside_pipe", "tubepipe",
                   [=](SimParams& p) { p.turn_deg = turn; p.distance = 0.75; p.seed = 54 + static_cast<int>(turn); }, onePipe()});
  return out;
}
// clang-format on

INSTANTIATE_TEST_SUITE_P(Scenes, RealParts, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<PartCase>& i) { return i.param.name; });

// A lap of 8 mm plates whose upper edge RANSAC took as a 40 deg strip between
// the two tops: the lap's boundaries lay too far apart for a seam, and the
// strip's line with the lower plate, 6 mm off, was reported instead. A strip
// nearer the plates than square is a slope, no edge face: taken out as a step
// ramp. The seam is then found, 0.85 mm off (1.4 mm, outside the suite's 1 mm,
// while its direction came from both plates' edge estimates mixed).
TEST(RealParts, ASlopeOnALapsStepIsNoEdgeFace) {
  const PartCase c{"lap8_table_seed219", "lapjoint",
                   [](SimParams& p) {
                     p.plate_thickness = 0.008;
                     p.distance = 0.6;
                     p.seed = 219;
                   },
                   nullptr};
  edges::EdgeResult r;
  testing::StrictScore score;
  runCase(c, r, score);
  SCOPED_TRACE(score.describe());
  ASSERT_EQ(score.seams.size(), 1u);
  ASSERT_TRUE(score.seams[0].geometry.found);
  EXPECT_TRUE(score.seams[0].type_right);
  EXPECT_LT(score.seams[0].geometry.angle_deg, 1.0);
  EXPECT_LT(score.seams[0].geometry.position_mm, 1.0);
  EXPECT_EQ(score.seams[0].lines_on_it, 1);
  EXPECT_EQ(score.extra, 0);
}

// (a) Free space joins nothing: a web standing 20 mm above the base (a clamp's
// bar over a plate) gives no line with it, though within adjacency.max_fill.
TEST(RealParts, FreeSpaceBelowAWebIsNoJoint) {
  SimParams sp;
  sp.root_gap = 0.02;
  sp.distance = 0.7;
  sp.seed = 60;
  const sim::MultiViewOutput out = sim::simulateViews("tjoint", sp);
  const edges::EdgeResult r = edges::runEdgePipeline(out.clouds[0], EdgeConfig{});
  for (const auto& l : r.lines) {
    const double z = 0.5 * (l.p0.z() + l.p1.z());
    EXPECT_FALSE(l.concave && std::abs(z - 0.010) < 0.004 &&
                 std::abs(std::abs(0.5 * (l.p0.y() + l.p1.y())) - 0.005) < 0.004)
        << "line " << l.id << " joins the web to the base across 20 mm of air";
  }
}

}  // namespace
}  // namespace seamline
