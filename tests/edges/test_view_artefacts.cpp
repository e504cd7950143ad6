// Planes the sensor makes (edges/view_artefacts.h): a strip seen edge-on and
// narrow in the image is the correlation window's smear across a depth edge;
// a table seen as flat but wide in the image, or a narrow face seen squarely,
// is a surface and stays. A plane the sensor sees through is no surface.
#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "edges/view_artefacts.h"
#include "edges/voxel_grid.h"

namespace seamline {
namespace {

constexpr double kFocal = 580;  // px, the Kinect's

// The table z = 0 seen by a pinhole camera at height `h` looking along +y,
// image rows [row0, row1) below the horizon, 400 columns.
PointCloud tableRows(double h, int row0, int row1) {
  PointCloud c;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.0005);
  for (int v = row0; v < row1; ++v)
    for (int u = -200; u < 200; ++u) {
      const double t = h * kFocal / v;  // where the ray meets the table
      c.points.emplace_back(float(t * u / kFocal), float(t), float(noise(rng)));
    }
  c.width = static_cast<std::uint32_t>(c.size());
  c.sensor_origin = Eigen::Vector3f(0, 0, float(h));
  return c;
}

// Every point, in voxels of 5 mm.
edges::VoxelGrid gridOf(const PointCloud& cloud) {
  std::vector<std::uint32_t> all(cloud.size());
  std::iota(all.begin(), all.end(), 0u);
  return edges::VoxelGrid(cloud, edges::CompactIndices(all), 0.005);
}

bool edgeOnStrip(const PointCloud& cloud) {
  const edges::VoxelGrid grid = gridOf(cloud);
  edges::Plane table;
  table.model.normal = Eigen::Vector3d::UnitZ();
  table.voxels.resize(grid.size());
  std::iota(table.voxels.begin(), table.voxels.end(), 0u);
  const edges::ViewSensors sensors{cloud.sensor_origin.cast<double>()};
  // Samples 1/580 rad apart, the Kinect's.
  return edges::isEdgeOnStrip(grid, table, sensors, {0.005, 1.0 / kFocal});
}

TEST(ViewArtefacts, AStripTenPixelsWideSeenAt83DegIsTheSensors) {
  // Rows 58-67 from 10 cm up: 0.87-1.0 m away, seen at 83-84 deg.
  EXPECT_TRUE(edgeOnStrip(tableRows(0.1, 58, 68)));
}

TEST(ViewArtefacts, ATableSeenAsFlatButWideInTheImageStays) {
  // The same rows and 48 more beyond: 0.87-5.8 m away, all past 82 deg.
  EXPECT_FALSE(edgeOnStrip(tableRows(0.1, 10, 68)));
}

TEST(ViewArtefacts, ANarrowFaceSeenAt60DegStays) {
  // Ten rows of the table from 0.6 m up, about 1 m away: 59 deg.
  EXPECT_FALSE(edgeOnStrip(tableRows(0.6, 340, 350)));
}

TEST(ViewArtefacts, AStripAnotherCaptureSeesSquarelyStays) {
  // The edge-on strip of the first test, and 30 % of its voxels again from a
  // second sensor 1 m above it.
  PointCloud c = tableRows(0.1, 58, 68);
  const auto first = static_cast<std::uint32_t>(c.size());
  for (double y = 0.87; y <= 1.0; y += 0.002)
    for (double x = -0.15; x <= 0.15; x += 0.002) c.points.emplace_back(float(x), float(y), 0.0f);
  std::vector<std::uint32_t> all(c.size());
  std::iota(all.begin(), all.end(), 0u);
  const std::vector<std::uint32_t> begins{0, first};
  const edges::VoxelGrid grid(c, edges::CompactIndices(all), 0.005, nullptr, &begins);
  edges::Plane table;
  table.voxels.resize(grid.size());
  std::iota(table.voxels.begin(), table.voxels.end(), 0u);
  const edges::ViewSensors sensors{Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0, 0.93, 1.0)};
  EXPECT_FALSE(edges::isEdgeOnStrip(grid, table, sensors, {0.005, 1.0 / kFocal}));
  // The first sensor alone calls it a strip.
  EXPECT_TRUE(edges::isEdgeOnStrip(grid, table, {sensors[0], sensors[0]}, {0.005, 1.0 / kFocal}));
}

TEST(ViewArtefacts, NoSensorNoVerdict) {
  const PointCloud c = tableRows(0.1, 58, 68);
  const edges::VoxelGrid grid = gridOf(c);
  edges::Plane table;
  table.voxels = {0, 1, 2, 3};
  EXPECT_FALSE(edges::isEdgeOnStrip(grid, table, {}, {}));
}

// Points on z = h over x in [-0.15, 0.15], y in [y0, y1], 2 mm apart.
void addPatch(PointCloud& c, double h, double y0, double y1) {
  for (double y = y0; y <= y1 + 1e-9; y += 0.002)
    for (double x = -0.15; x <= 0.15 + 1e-9; x += 0.002) c.points.emplace_back(float(x), float(y), float(h));
}

// A face square to the floor at y, 10 mm tall around z = 0.1.
void addUpright(PointCloud& c, double y) {
  for (double z = 0.095; z <= 0.105 + 1e-9; z += 0.002)
    for (double x = -0.15; x <= 0.15 + 1e-9; x += 0.002) c.points.emplace_back(float(x), float(y), float(z));
}

// The plane z = 0.1 over the points above 93 mm, seen from 1 m up.
bool seenThrough(const PointCloud& c) {
  const edges::VoxelGrid grid = gridOf(c);
  edges::Plane p;
  p.model.normal = Eigen::Vector3d::UnitZ();
  p.model.d = -0.1;
  for (std::uint32_t v = 0; v < grid.size(); ++v)
    if (grid.centroid(v).z() > 0.093) p.voxels.push_back(v);
  return edges::isSeenThrough(grid, p, {Eigen::Vector3d(0.05, 0.05, 1.0)}, {0.005, 0});
}

TEST(ViewArtefacts, APlaneAcrossTwoUprightStripsWithFloorSeenBetweenIsNoSurface) {
  PointCloud c;
  addUpright(c, 0);              // a web's top edge
  addUpright(c, 0.14);           // a plate's front face, 14 cm away
  addPatch(c, 0.0, -0.05, 0.2);  // the floor, seen between them
  EXPECT_TRUE(seenThrough(c));
}

TEST(ViewArtefacts, FloorSeenThroughLessThanTheStripsFillStays) {
  // Seen through along one row between them: fewer cells than they fill.
  PointCloud c;
  addUpright(c, 0);
  addUpright(c, 0.14);
  addPatch(c, 0.0, 0.07, 0.07);
  EXPECT_FALSE(seenThrough(c));
}

TEST(ViewArtefacts, ASurfaceJustBelowIsNotSeenThrough) {
  // 1 cm below the plane (under 3 thresholds): its own noise, not free space.
  PointCloud c;
  addUpright(c, 0);
  addUpright(c, 0.14);
  addPatch(c, 0.09, -0.05, 0.2);
  EXPECT_FALSE(seenThrough(c));
}

TEST(ViewArtefacts, AChannelsTwoFlangesWithItsFloorSeenBetweenStay) {
  PointCloud c;
  addPatch(c, 0.1, 0, 0.01);  // flat along the plane, each of them
  addPatch(c, 0.1, 0.14, 0.15);
  addPatch(c, 0.0, -0.05, 0.2);
  EXPECT_FALSE(seenThrough(c));
}

TEST(ViewArtefacts, TwoPlatesWithAGapAreNotSeenThrough) {
  PointCloud c;
  addPatch(c, 0.1, 0, 0.07);
  addPatch(c, 0.1, 0.074, 0.15);  // a 4 mm root gap
  addPatch(c, 0.0, -0.05, 0.2);
  EXPECT_FALSE(seenThrough(c));
}

TEST(ViewArtefacts, TwoUprightStripsWithNothingSeenBetweenStay) {
  // No evidence of free space: nothing behind the strips was seen.
  PointCloud c;
  addUpright(c, 0);
  addUpright(c, 0.14);
  EXPECT_FALSE(seenThrough(c));
}

}  // namespace
}  // namespace seamline
