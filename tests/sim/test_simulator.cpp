#include <gtest/gtest.h>

#include <cmath>

#include "core/cloud_io.h"
#include "core/errors.h"
#include "sim/convex_solid.h"
#include "sim/sensor_model.h"
#include "sim/simulator.h"

namespace seamline {
namespace {

TEST(ConvexSolid, RayHitsBoxFaceAtTheRightDistance) {
  const sim::ConvexSolid box = sim::makeAlignedBox("b", {-1, -1, -1}, {1, 1, 1});
  sim::RayHit hit;
  ASSERT_TRUE(sim::intersect(box, {0, 0, 5}, {0, 0, -1}, 0, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4.0);
  EXPECT_TRUE(hit.normal.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_FALSE(sim::intersect(box, {3, 0, 5}, {0, 0, -1}, 0, hit));
}

TEST(SensorModel, KinectSigmaFollowsNguyen) {
  const auto k = sim::makeSensorModel(SensorKind::Kinect);
  EXPECT_NEAR(k.depthSigma(0.4), 0.0012, 1e-12);
  EXPECT_NEAR(k.depthSigma(0.9), 0.0012 + 0.0019 * 0.25, 1e-12);
  const auto d = sim::makeSensorModel(SensorKind::D435);
  EXPECT_NEAR(d.depthSigma(0.3), 0.000335, 0.00001);
  EXPECT_THROW(parseConfigText("sim:\n  sensor: lidar\n", "t", Config{}, nullptr), Error);
}

TEST(Simulator, OrganizedCloudInTheSensorFrame) {
  SimParams p;
  p.width = 160;
  p.height = 120;
  const sim::SimOutput out = sim::simulate("tjoint", p);
  EXPECT_EQ(out.cloud.width, 160u);
  EXPECT_EQ(out.cloud.height, 120u);
  EXPECT_EQ(out.cloud.size(), 160u * 120u);
  EXPECT_GT(countFinite(out.cloud), 160u * 120u * 9 / 10) << "the table fills the frame";
  // Depth is along +z and near the configured distance at the image centre.
  const Eigen::Vector3f c = out.cloud.points[60 * 160 + 80];
  EXPECT_NEAR(c.z(), p.distance, 0.05);
}

TEST(Simulator, SameSeedSameCloudOtherSeedOtherNoise) {
  SimParams p;
  p.width = 120;
  p.height = 90;
  const auto a = sim::simulate("corner", p), b = sim::simulate("corner", p);
  p.seed = 2;
  const auto c = sim::simulate("corner", p);
  int same = 0, differ = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    if (!isFinite(a.cloud.points[i])) continue;
    EXPECT_EQ(a.cloud.points[i], b.cloud.points[i]);
    (a.cloud.points[i] == c.cloud.points[i] ? same : differ)++;
  }
  EXPECT_GT(differ, same);
}

TEST(Simulator, NoiseMatchesTheModelOnTheTable) {
  // The table is a plane: residuals of an ideal and a noisy render differ by the sensor's sigma.
  SimParams p;
  p.width = 320;
  p.height = 240;
  p.flying_pixel_rate = 0;
  p.outlier_rate = 0;
  p.elevation_deg = 89;  // looking straight down: depth differences are depth noise
  p.sensor = SensorKind::Ideal;
  const auto ideal = sim::simulate("box", p);
  p.sensor = SensorKind::Kinect;
  const auto noisy = sim::simulate("box", p);
  double sum2 = 0, z = 0;
  int n = 0;
  for (std::size_t i = 0; i < ideal.cloud.size(); ++i) {
    const auto& q = ideal.cloud.points[i];
    const auto& r = noisy.cloud.points[i];
    if (!isFinite(q) || !isFinite(r)) continue;
    sum2 += (r.z() - q.z()) * (r.z() - q.z());
    z += q.z();
    ++n;
  }
  ASSERT_GT(n, 1000);
  const double sigma = std::sqrt(sum2 / n);
  const double expected = sim::makeSensorModel(SensorKind::Kinect).depthSigma(z / n);
  EXPECT_NEAR(sigma, expected, 0.1 * expected);
}

TEST(Simulator, TruthKnowsWhatTheCameraSees) {
  SimParams p;
  const auto out = sim::simulate("tjoint", p);
  int seen = 0, hidden = 0;
  for (const auto& e : out.truth.edges) {
    if (!e.seam) continue;
    (e.visible_fraction > 0.9 ? seen : hidden)++;
  }
  // A camera on one side of the web sees one fillet and not the other.
  EXPECT_EQ(seen, 1);
  EXPECT_EQ(hidden, 1);
  const std::string path = ::testing::TempDir() + "/t.truth";
  sim::writeTruthFile(out.truth, path);
  const sim::Truth back = sim::readTruthFile(path);
  ASSERT_EQ(back.edges.size(), out.truth.edges.size());
  EXPECT_TRUE(back.edges[0].p0.isApprox(out.truth.edges[0].p0, 1e-5));
}

TEST(Simulator, UnknownSceneIsAnError) { EXPECT_THROW(sim::simulate("teapot", SimParams{}), Error); }

}  // namespace
}  // namespace seamline
