// Real sensors' artefacts (issue 22, deliverable 1): Kinect disparity steps and
// correlation window, flying pixels, specular dropouts, D435 grazing holes; and
// captures from several poses. Each against its model's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/cloud_io.h"
#include "core/config.h"
#include "sim/multi_view.h"
#include "sim/sensor_artefacts.h"
#include "sim/simulator.h"

namespace seamline {
namespace {

SimParams small(SensorKind sensor) {
  SimParams p;
  p.sensor = sensor;
  p.width = 320;
  p.height = 240;
  p.focal_px = 525.0 / 2;
  return p;
}

std::size_t finite(const PointCloud& c) {
  return static_cast<std::size_t>(
      std::count_if(c.points.begin(), c.points.end(), [](const auto& q) { return isFinite(q); }));
}

TEST(SensorArtefacts, KinectDisparityStepsGrowWithTheSquareOfDepth) {
  // Khoshelham and Oude Elberink 2012: 1.4 mm at 0.7 m, 7 cm at 5 m.
  EXPECT_NEAR(sim::kinectDisparityStep(0.7), 0.0014, 0.0001);
  EXPECT_NEAR(sim::kinectDisparityStep(5.0), 0.072, 0.002);
  // Quantised depths are the steps' levels: two depths within one step share one.
  const double z = 0.7, step = sim::kinectDisparityStep(z);
  EXPECT_NEAR(sim::quantiseKinectDepth(z), z, 0.5 * step + 1e-9);
  std::set<double> levels;
  for (double d = 0.69; d < 0.71; d += 1e-5) levels.insert(sim::quantiseKinectDepth(d));
  EXPECT_NEAR(static_cast<double>(levels.size()), 0.02 / step, 2.0);
  // In a capture: depths on the table cluster on those levels.
  SimParams p = small(SensorKind::Kinect);
  p.disparity_steps = true;
  p.flying_pixel_rate = p.outlier_rate = 0;
  const PointCloud c = sim::simulate("box", p).cloud;
  int onLevel = 0, n = 0;
  for (const auto& q : c.points) {
    if (!isFinite(q)) continue;
    ++n;
    onLevel += std::abs(sim::quantiseKinectDepth(q.z()) - q.z()) < 1e-6;
  }
  EXPECT_EQ(onLevel, n);
}

TEST(SensorArtefacts, CorrelationWindowKeepsPlanesAndSmearsDepthEdges) {
  SimParams p = small(SensorKind::Ideal);
  const auto sharp = sim::simulate("box", p);
  p.correlation_window_px = 9;
  const auto smeared = sim::simulate("box", p);
  // On the table's interior the depth is unchanged (1 / z is affine on a plane);
  // near the box's silhouette pixels take depths between box and table.
  const int W = 320, H = 240;
  int planar = 0, changed = 0, between = 0;
  for (int v = 6; v < H - 6; ++v)
    for (int u = 6; u < W - 6; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const auto& a = sharp.cloud.points[i];
      const auto& b = smeared.cloud.points[i];
      if (!isFinite(a) || !isFinite(b)) continue;
      const double dz = std::abs(a.z() - b.z());
      bool edge = false;  // a depth jump of over 2 cm within the window
      for (int dv = -4; dv <= 4 && !edge; ++dv)
        for (int du = -4; du <= 4 && !edge; ++du) {
          const auto& q = sharp.cloud.points[(v + dv) * W + (u + du)];
          edge = isFinite(q) && std::abs(q.z() - a.z()) > 0.02;
        }
      if (!edge) {
        planar += dz < 2e-4;
        changed += dz >= 2e-4;
      } else {
        between += dz > 0.005;
      }
    }
  EXPECT_GT(planar, 20 * std::max(1, changed)) << "planes (and creases) move little";
  EXPECT_GT(between, 300) << "depth edges become ramps";
}

TEST(SensorArtefacts, FlyingPixelsLieBetweenForegroundAndBackground) {
  SimParams p = small(SensorKind::Ideal);
  const auto clean = sim::simulate("box", p);
  p.sensor = SensorKind::Kinect;
  p.outlier_rate = 0;
  p.flying_pixel_rate = 1.0;
  const auto flying = sim::simulate("box", p);
  p.flying_pixel_rate = 0.0;
  const auto none = sim::simulate("box", p);
  // Far from both the box's top (z of the camera 0.6-0.7) and the table: mixed depths.
  auto offSurface = [&](const PointCloud& c) {
    int k = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (isFinite(c.points[i]) && isFinite(clean.cloud.points[i]) &&
          std::abs(c.points[i].z() - clean.cloud.points[i].z()) > 0.02)
        ++k;
    return k;
  };
  EXPECT_GT(offSurface(flying.cloud), 50);
  EXPECT_GT(offSurface(flying.cloud), 10 * std::max(1, offSurface(none.cloud)));
}

TEST(SensorArtefacts, BrightMetalLosesReturnsNearTheMirrorDirectionTheTableDoesNot) {
  SimParams p = small(SensorKind::Kinect);
  p.elevation_deg = 89;  // straight down: the box top faces the sensor
  const auto plain = sim::simulate("box", p);
  p.specular_cone_deg = 10;
  p.specular_dropout = 1.0;
  const auto shiny = sim::simulate("box", p);
  // The centre of the image is the box top: a hole; the table around it stays.
  const int W = 320;
  const std::size_t centre = 120 * W + 160;
  EXPECT_TRUE(isFinite(plain.cloud.points[centre]));
  EXPECT_FALSE(isFinite(shiny.cloud.points[centre]));
  EXPECT_TRUE(isFinite(shiny.cloud.points[5 * W + 5])) << "the table is not bright metal";
  EXPECT_LT(finite(shiny.cloud) + 3000, finite(plain.cloud)) << "the box top (a twentieth of the image) is lost";
  EXPECT_NEAR(sim::dropoutChance(p, std::cos(5 * M_PI / 180), true), 1.0, 1e-12);
  EXPECT_EQ(sim::dropoutChance(p, std::cos(5 * M_PI / 180), false), 0.0);
  EXPECT_EQ(sim::dropoutChance(p, std::cos(20 * M_PI / 180), true), 0.0);
}

TEST(SensorArtefacts, D435HolesGrowAtGrazingAngles) {
  SimParams p = small(SensorKind::D435);
  p.distance = 0.5;
  p.elevation_deg = 25;  // the table seen at 65 deg incidence in the middle, more farther up
  const auto plain = sim::simulate("box", p);
  p.grazing_holes_deg = 60;
  const auto holes = sim::simulate("box", p);
  EXPECT_LT(finite(holes.cloud), finite(plain.cloud) * 9 / 10);
  EXPECT_EQ(sim::dropoutChance(p, std::cos(55 * M_PI / 180), false), 0.0);
  EXPECT_NEAR(sim::dropoutChance(p, std::cos(70.5 * M_PI / 180), false), 0.5, 1e-9);
  EXPECT_NEAR(sim::dropoutChance(p, std::cos(81 * M_PI / 180), false), 1.0, 1e-9);
}

TEST(MultiView, EachCloudInTheWorldFrameWithItsPose) {
  SimParams p = small(SensorKind::Kinect);
  p.views = 2;
  p.plate_thickness = 0.006;
  p.azimuth_deg = 0;
  const sim::MultiViewOutput out = sim::simulateViews("tjoint", p);
  ASSERT_EQ(out.clouds.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& cam = out.cameras[k];
    EXPECT_TRUE(out.clouds[k].sensor_origin.isApprox(cam.eye.cast<float>()));
    EXPECT_TRUE(
        out.clouds[k].sensor_orientation.toRotationMatrix().isApprox(cam.world_from_camera.cast<float>(), 1e-5f));
    // World frame: the table is at z = 0.
    int onTable = 0;
    for (const auto& q : out.clouds[k].points) onTable += isFinite(q) && std::abs(q.z()) < 0.006;
    EXPECT_GT(onTable, 10000);
  }
  EXPECT_GT((out.cameras[0].eye - out.cameras[1].eye).norm(), 0.5) << "opposite sides";
  // One view sees one fillet of the 6 mm web; the two see both.
  int seen = 0;
  for (const auto& e : out.truth.edges) seen += e.seam && e.visible_fraction > 0.9;
  EXPECT_EQ(seen, 2);
  // The pose survives a PCD file.
  const std::string path = ::testing::TempDir() + "/view.pcd";
  saveCloudPcd(out.clouds[1], path);
  const PointCloud back = loadCloud(path);
  EXPECT_TRUE(back.sensor_origin.isApprox(out.clouds[1].sensor_origin, 1e-5f));
  EXPECT_TRUE(back.sensor_orientation.isApprox(out.clouds[1].sensor_orientation, 1e-5f));
}

TEST(Truth, JointAndFitUpColumnsRoundTripAndOldRowsStillRead) {
  SimParams p = small(SensorKind::Ideal);
  p.root_gap = 0.002;
  p.high_low = 0.001;
  const auto out = sim::simulate("buttjoint", p);
  const std::string path = ::testing::TempDir() + "/butt.truth";
  sim::writeTruthFile(out.truth, path);
  const sim::Truth back = sim::readTruthFile(path);
  ASSERT_EQ(back.edges.size(), out.truth.edges.size());
  EXPECT_EQ(back.edges[0].joint, JointKind::Butt);
  EXPECT_NEAR(back.edges[0].gap, 0.002, 1e-6);
  EXPECT_NEAR(back.edges[0].high_low, 0.001, 1e-6);
  const std::string old = ::testing::TempDir() + "/old.truth";
  {
    std::FILE* f = std::fopen(old.c_str(), "w");
    std::fputs("# seamline truth v1\nedge 0 0 0 1 0 0 1 1 0.500\n", f);
    std::fclose(f);
  }
  const sim::Truth o = sim::readTruthFile(old);
  ASSERT_EQ(o.edges.size(), 1u);
  EXPECT_EQ(o.edges[0].joint, JointKind::Fillet);
  EXPECT_EQ(o.edges[0].gap, 0.0);
}

}  // namespace
}  // namespace seamline
