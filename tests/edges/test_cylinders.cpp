// Pipe-to-plate seams and square tubes on plates (issue 11, items 3 and 4),
// against the simulator's truth in millimetres and degrees.
#include <gtest/gtest.h>

#include <cmath>

#include "edges/edge_pipeline.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

namespace seamline {
namespace {

struct PipeCase {
  double tilt_deg;
  double azimuth;
  std::uint64_t seed;
};

class PipeSeam : public ::testing::TestWithParam<PipeCase> {};

TEST_P(PipeSeam, RadiusAndCurveWithinTolerance) {
  const PipeCase pc = GetParam();
  SimParams sp;
  sp.sensor = SensorKind::Kinect;
  sp.distance = 0.6;
  sp.azimuth_deg = pc.azimuth;
  sp.tilt_deg = pc.tilt_deg;
  sp.seed = pc.seed;
  const sim::SimOutput sim = sim::simulate("pipe", sp);
  ASSERT_EQ(sim.truth.curves.size(), 1u);
  const sim::TruthCurve& truth = sim.truth.curves[0];
  ASSERT_GT(truth.visibleFraction(), 0.2) << "the pose shows too little of the seam";
  const edges::EdgeResult r = edges::runEdgePipeline(sim.cloud, EdgeConfig{});

  ASSERT_EQ(r.cylinders.size(), 1u);
  const edges::FoundCylinder& c = r.cylinders[0];
  EXPECT_NEAR(c.model.radius, 0.0603 / 2, 0.001);
  const double axisAngle = std::acos(std::min(1.0, std::abs(c.model.axis.dot(truth.axis)))) * 180 / M_PI;
  EXPECT_LT(axisAngle, 1.0);

  // The seam: the concave curve (the pipe's flat top end gives a convex one).
  const edges::EdgeCurve* best = nullptr;
  int concave = 0;
  for (const auto& k : r.curves) {
    if (!k.concave) continue;
    ++concave;
    if (!best || k.points.size() > best->points.size()) best = &k;
  }
  ASSERT_TRUE(best) << "no concave curve among " << r.curves.size();
  EXPECT_EQ(concave, 1);
  EXPECT_EQ(best->kind, pc.tilt_deg > 2 ? "ellipse" : "circle");
  // On the plate: the plane the pipe stands on, whose normal is the truth's plate normal.
  EXPECT_LT(std::abs(r.planes[best->plane].model.signedDistance(truth.center)), 0.002);
  // Every sample within 1.5 mm RMS of the true curve, and on its seen part.
  double sum = 0;
  for (const auto& q : best->points) {
    const double d = testing::distanceToPolyline(q.position, truth.points);
    sum += d * d;
    EXPECT_NEAR(q.tangent.norm(), 1.0, 1e-9);
    EXPECT_NEAR(q.normal.norm(), 1.0, 1e-9);
    EXPECT_LT(std::abs(q.tangent.dot(q.normal)), 1e-6);
  }
  const double rms = std::sqrt(sum / best->points.size());
  EXPECT_LT(rms * 1000, 1.5) << "seam points RMS to the true curve";
  // Trimmed to the seen part: at least 60 % of what the camera sees of the seam,
  // and not much more (the samples are 5 mm apart).
  std::size_t seen = 0;
  for (bool v : truth.visible) seen += v;
  const double seenLength = 0.001 * seen;
  EXPECT_GT(best->length(), 0.6 * seenLength);
  EXPECT_LT(best->length(), seenLength + 0.02);
}

INSTANTIATE_TEST_SUITE_P(Kinect60cm, PipeSeam,
                         ::testing::Values(PipeCase{0, 0, 21}, PipeCase{0, 30, 22}, PipeCase{20, 180, 23},
                                           PipeCase{20, -30, 24}),
                         [](const ::testing::TestParamInfo<PipeCase>& i) {
                           std::string s = "tilt" + std::to_string(static_cast<int>(i.param.tilt_deg)) + "_az" +
                                           std::to_string(static_cast<int>(i.param.azimuth));
                           for (char& ch : s)
                             if (ch == '-') ch = 'm';
                           return s;
                         });

TEST(PipeSeam, NoCylinderWithoutAPipe) {
  SimParams sp;
  sp.seed = 25;
  for (const char* scene : {"tjoint", "corner", "box"}) {
    const sim::SimOutput sim = sim::simulate(scene, sp);
    const edges::EdgeResult r = edges::runEdgePipeline(sim.cloud, EdgeConfig{});
    EXPECT_TRUE(r.cylinders.empty()) << scene << ": " << r.cylinders.size() << " cylinders, radius "
                                     << (r.cylinders.empty() ? 0 : r.cylinders[0].model.radius);
    EXPECT_TRUE(r.curves.empty()) << scene;
  }
}

struct TubeCase {
  SensorKind sensor;
  double distance, azimuth;
  std::uint64_t seed;
};

class SquareTube : public ::testing::TestWithParam<TubeCase> {};

TEST_P(SquareTube, TheFilletsOfTheSeenFacesAreConcaveSeams) {
  const TubeCase tc = GetParam();
  SimParams sp;
  sp.sensor = tc.sensor;
  sp.distance = tc.distance;
  sp.azimuth_deg = tc.azimuth;
  sp.seed = tc.seed;
  const sim::SimOutput sim = sim::simulate("squaretube", sp);
  const edges::EdgeResult r = edges::runEdgePipeline(sim.cloud, EdgeConfig{});
  const testing::SceneScore score = testing::scoreEdges(sim.truth, r.lines);
  SCOPED_TRACE(score.describe());
  ASSERT_GE(score.seams.size(), 2u) << "the pose should show two faces";
  const bool lidar = tc.sensor == SensorKind::LineScanner;
  for (const auto& m : score.seams) {
    ASSERT_TRUE(m.found);
    EXPECT_TRUE(r.lines[m.line].concave);
    EXPECT_LT(m.angle_deg, lidar ? 1.5 : 0.5);
    EXPECT_LT(m.position_mm, lidar ? 2.5 : 1.0);
    EXPECT_LT(m.endpoint_mm, lidar ? 15.0 : 8.0);
  }
  EXPECT_LE(score.extra_concave, 2);
}

INSTANTIATE_TEST_SUITE_P(
    Sensors, SquareTube,
    ::testing::Values(TubeCase{SensorKind::Kinect, 0.7, 0, 31}, TubeCase{SensorKind::Kinect, 0.8, 20, 32},
                      TubeCase{SensorKind::D435, 0.5, -15, 33}, TubeCase{SensorKind::LineScanner, 0.75, 10, 34}),
    [](const ::testing::TestParamInfo<TubeCase>& i) {
      std::string s = std::string(enumName(i.param.sensor)) + "_az" + std::to_string(static_cast<int>(i.param.azimuth));
      for (char& ch : s)
        if (ch == '-') ch = 'm';
      return s;
    });

}  // namespace
}  // namespace seamline
