// Scale from the data (issue 11, item 1): the sampling and noise estimates on
// simulated Kinect, D435 and line-scanner clouds against the sensor models, and
// the parameters derived from them.
#include <gtest/gtest.h>

#include <cmath>

#include "edges/cloud_scale.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"
#include "sim/sensor_model.h"
#include "sim/simulator.h"

namespace seamline {
namespace {

std::vector<std::uint32_t> finiteIndices(const PointCloud& c) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < c.size(); ++i)
    if (isFinite(c.points[i])) out.push_back(i);
  return out;
}

// The same points as an unorganized cloud (as LiDAR files come).
PointCloud unorganized(const PointCloud& c) {
  PointCloud out;
  for (const auto& p : c.points)
    if (isFinite(p)) out.points.push_back(p);
  out.width = static_cast<std::uint32_t>(out.points.size());
  return out;
}

// The median depth of the cloud's points.
double medianDepth(const PointCloud& c) {
  std::vector<double> z;
  for (const auto& p : c.points)
    if (isFinite(p)) z.push_back(p.z());
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  return z[z.size() / 2];
}

struct Expect {
  SensorKind sensor;
  double distance;
};

class ScaleEstimate : public ::testing::TestWithParam<Expect> {};

TEST_P(ScaleEstimate, MatchesTheSensorModel) {
  const Expect e = GetParam();
  SimParams sp;
  sp.sensor = e.sensor;
  sp.distance = e.distance;
  sp.seed = 3;
  const sim::SimOutput sim = sim::simulate("tjoint", sp);
  const edges::CloudScale s = edges::estimateScale(sim.cloud, finiteIndices(sim.cloud), 1);
  const sim::SensorModel model = sim::makeSensorModel(e.sensor);
  const double z = medianDepth(sim.cloud);
  // A pixel at the median depth, on a surface seen at 35 to 55 deg (the table
  // and the part at 55 deg elevation): one to 1.8 pixels apart.
  const double pixel = z / sim.camera.fx;
  EXPECT_GT(s.spacing, 0.8 * pixel) << "spacing " << s.spacing;
  EXPECT_LT(s.spacing, 1.8 * pixel) << "spacing " << s.spacing;
  const double rowPixel = z / sim.camera.fy;
  EXPECT_GT(s.line_spacing, 0.8 * rowPixel) << "line spacing " << s.line_spacing;
  EXPECT_LT(s.line_spacing, 2.2 * rowPixel) << "line spacing " << s.line_spacing;
  EXPECT_EQ(s.line_scanner, e.sensor == SensorKind::LineScanner);
  // Noise along the ray, seen across a surface at 35-55 deg: between 0.5 and 1.2
  // sigma at the median depth (the D435's 0.5 mm depth units add 0.14 mm).
  double sigma = model.depthSigma(z);
  if (model.depth_unit > 0) sigma = std::hypot(sigma, model.depth_unit / std::sqrt(12.0));
  EXPECT_GT(s.noise, 0.5 * sigma) << "noise " << s.noise << " sigma " << sigma;
  EXPECT_LT(s.noise, 1.2 * sigma) << "noise " << s.noise << " sigma " << sigma;

  // The unorganized path (a hash grid) measures the same cloud alike.
  const PointCloud flat = unorganized(sim.cloud);
  const edges::CloudScale u = edges::estimateScale(flat, finiteIndices(flat), 1);
  EXPECT_NEAR(u.spacing, s.spacing, 0.25 * s.spacing);
  EXPECT_NEAR(u.line_spacing, s.line_spacing, 0.25 * s.line_spacing);
  EXPECT_NEAR(u.noise, s.noise, 0.3 * s.noise);
  EXPECT_EQ(u.line_scanner, s.line_scanner);
}

INSTANTIATE_TEST_SUITE_P(Sensors, ScaleEstimate,
                         ::testing::Values(Expect{SensorKind::Kinect, 0.6}, Expect{SensorKind::Kinect, 0.9},
                                           Expect{SensorKind::D435, 0.35}, Expect{SensorKind::LineScanner, 0.75}),
                         [](const ::testing::TestParamInfo<Expect>& i) {
                           return std::string(enumName(i.param.sensor)) + "_" +
                                  std::to_string(static_cast<int>(i.param.distance * 100)) + "cm";
                         });

TEST(DerivedParams, KinectKeepsTheFixedDefaultsAndLineScannersGetCoarser) {
  EdgeConfig c;
  edges::CloudScale kinect;
  kinect.spacing = 0.0015;
  kinect.line_spacing = 0.0018;
  const edges::DerivedParams k = edges::deriveParams(c, kinect);
  EXPECT_DOUBLE_EQ(k.voxel_size, 0.005);
  EXPECT_DOUBLE_EQ(k.near_distance, 0.015);
  EXPECT_EQ(k.min_points, 8);
  EXPECT_DOUBLE_EQ(k.max_gap, 0.015);
  EXPECT_DOUBLE_EQ(k.min_length, 0.02);

  edges::CloudScale lidar;
  lidar.spacing = 0.002;
  lidar.line_spacing = 0.006;
  const edges::DerivedParams l = edges::deriveParams(c, lidar);
  EXPECT_DOUBLE_EQ(l.voxel_size, 0.012);
  EXPECT_DOUBLE_EQ(l.near_distance, 0.036);
  EXPECT_EQ(l.min_points, 3);  // 200 mm^2 is 1.4 voxels of 12 mm
  EXPECT_DOUBLE_EQ(l.max_gap, 0.036);

  // What the config sets is used as it is.
  c.planes.voxel_size = 0.004;
  c.adjacency.near_distance = 0.02;
  c.adjacency.min_points = 5;
  c.lines.max_gap = 0.01;
  const edges::DerivedParams set = edges::deriveParams(c, lidar);
  EXPECT_DOUBLE_EQ(set.voxel_size, 0.004);
  EXPECT_DOUBLE_EQ(set.near_distance, 0.02);
  EXPECT_EQ(set.min_points, 5);
  EXPECT_DOUBLE_EQ(set.max_gap, 0.01);
}

TEST(ScaleEstimate, ReportedByThePipeline) {
  SimParams sp;
  sp.sensor = SensorKind::LineScanner;
  sp.seed = 4;
  const sim::SimOutput sim = sim::simulate("tjoint", sp);
  const edges::EdgeResult r = edges::runEdgePipeline(sim.cloud, EdgeConfig{});
  EXPECT_TRUE(r.scale.line_scanner);
  EXPECT_GT(r.derived.voxel_size, 0.005);
  EXPECT_DOUBLE_EQ(r.derived.voxel_size, r.rerun->grid->voxelSize());
  EXPECT_NEAR(edges::medianPlaneRms(r), 0.0015, 0.0008);  // the model's 1.5 mm
  EXPECT_NE(edges::describeScale(r).find("scan lines"), std::string::npos) << edges::describeScale(r);
}

}  // namespace
}  // namespace seamline
