// A merged cloud's per-point sensor positions (fields vp_x vp_y vp_z, issue 25):
// written and read back as views, and still a PCD other tools open.
#include <gtest/gtest.h>

#include <fstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "core/cloud_io.h"
#include "core/errors.h"

namespace seamline {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/" + name; }

// Three views: from A, from B, from A again (a third capture from A's pose).
PointCloud threeViews() {
  PointCloud c;
  for (int i = 0; i < 30; ++i) {
    c.points.emplace_back(0.01f * i, 0.02f * (i % 5), 0.5f);
    c.colors.push_back(Rgb{static_cast<std::uint8_t>(i), 10, 20});
  }
  c.width = 30;
  c.views = {{0, {1.f, 2.f, 3.f}}, {10, {-1.f, 0.5f, 2.f}}, {25, {1.f, 2.f, 3.f}}};
  c.sensor_origin = c.views.front().origin;
  return c;
}

void expectSameViews(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.views.size(), b.views.size());
  for (std::size_t k = 0; k < a.views.size(); ++k) {
    EXPECT_EQ(a.views[k].begin, b.views[k].begin);
    EXPECT_EQ(a.views[k].origin, b.views[k].origin);
  }
  EXPECT_EQ(a.sensor_origin, b.sensor_origin);
}

TEST(ViewpointFields, MergedCloudKeepsEveryPointsSensorThroughAFile) {
  const PointCloud c = threeViews();
  saveCloudPcd(c, tmp("merged.pcd"));
  const PointCloud back = loadCloud(tmp("merged.pcd"));
  expectSameViews(c, back);
  ASSERT_EQ(back.size(), c.size());
  EXPECT_EQ(back.points[12], c.points[12]);
  EXPECT_EQ(back.colors[12].r, 12);
}

TEST(ViewpointFields, PclOpensItAndItsOtherEncodingsReadBack) {
  const PointCloud c = threeViews();
  saveCloudPcd(c, tmp("merged2.pcd"));
  pcl::PointCloud<pcl::PointXYZRGB> xyz;
  ASSERT_EQ(pcl::io::loadPCDFile(tmp("merged2.pcd"), xyz), 0);  // x y z rgb as usual
  ASSERT_EQ(xyz.size(), 30u);
  EXPECT_FLOAT_EQ(xyz[7].x, 0.07f);
  EXPECT_EQ(xyz[7].r, 7);
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(tmp("merged2.pcd"), blob), 0);
  std::vector<std::string> names;
  for (const auto& f : blob.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "rgb", "vp_x", "vp_y", "vp_z"}));
  pcl::PCDWriter w;
  ASSERT_EQ(w.writeBinaryCompressed(tmp("merged-bc.pcd"), blob), 0);
  ASSERT_EQ(w.writeASCII(tmp("merged-a.pcd"), blob), 0);
  expectSameViews(c, loadCloud(tmp("merged-bc.pcd")));
  expectSameViews(c, loadCloud(tmp("merged-a.pcd")));
}

TEST(ViewpointFields, ACloudInTheRobotBaseSaysSoAndDoesNotMixWithSensorFrames) {
  PointCloud c = threeViews();
  c.robot_frame = true;
  saveCloudPcd(c, tmp("robot.pcd"));
  const PointCloud back = loadCloud(tmp("robot.pcd"));
  EXPECT_TRUE(back.robot_frame);
  saveCloudPcd(threeViews(), tmp("sensor.pcd"));
  EXPECT_FALSE(loadCloud(tmp("sensor.pcd")).robot_frame);
  pcl::PointCloud<pcl::PointXYZ> xyz;
  EXPECT_EQ(pcl::io::loadPCDFile(tmp("robot.pcd"), xyz), 0) << "the mark is a comment line";
  EXPECT_TRUE(concatenateClouds({back, back}).robot_frame);
  PointCloud sensor = threeViews();
  EXPECT_THROW(concatenateClouds({back, sensor}), Error);
}

TEST(ViewpointFields, OneSensorForAllIsNoViewsAndABadOneIsAnError) {
  PointCloud c = threeViews();
  c.views = {{0, {0.f, 0.f, 0.f}}};
  saveCloudPcd(c, tmp("one.pcd"));
  const PointCloud back = loadCloud(tmp("one.pcd"));
  EXPECT_TRUE(back.views.empty()) << "one origin: no vp fields, no views";
  std::ofstream(tmp("vp-nan.pcd")) << "VERSION 0.7\nFIELDS x y z vp_x vp_y vp_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
                                      "COUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                                      "0 0 1 0 0 0\n0 1 1 nan 0 0\n";
  try {
    loadCloud(tmp("vp-nan.pcd"));
    ADD_FAILURE() << "a NaN sensor position was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("point 2: vp_x vp_y vp_z"), std::string::npos) << e.what();
  }
  std::ofstream(tmp("vp-one.pcd"))
      << "VERSION 0.7\nFIELDS x y z vp_x vp_y vp_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
         "COUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 9 9 9 1 0 0 0\nPOINTS 2\nDATA ascii\n"
         "0 0 1 1 2 3\n0 1 1 1 2 3\n";
  const PointCloud one = loadCloud(tmp("vp-one.pcd"));
  EXPECT_TRUE(one.views.empty());
  EXPECT_EQ(one.sensor_origin, Eigen::Vector3f(1, 2, 3)) << "the points' own sensor position wins over VIEWPOINT";
}

}  // namespace
}  // namespace seamline
