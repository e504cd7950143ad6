// Planes the sensor makes (edges/view_artefacts.h): a strip seen edge-on and
// narrow in the image is the correlation window's smear across a depth edge;
// a table seen as flat but wide in the image, or a narrow face seen squarely,
// is a surface and stays.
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

bool edgeOnStrip(const PointCloud& cloud) {
  std::vector<std::uint32_t> all(cloud.size());
  std::iota(all.begin(), all.end(), 0u);
  const edges::VoxelGrid grid(cloud, edges::CompactIndices(all), 0.005);
  edges::Plane table;
  table.model.normal = Eigen::Vector3d::UnitZ();
  table.voxels.resize(grid.size());
  std::iota(table.voxels.begin(), table.voxels.end(), 0u);
  const edges::ViewSensors sensors{cloud.sensor_origin.cast<double>()};
  // Samples 1/580 of the range apart across the rays: 1.7 mm at 1 m.
  return edges::isEdgeOnStrip(grid, table, sensors, {0.005, 0.0017, 0.005});
}

TEST(ViewArtefacts, AStripTenPixelsWideSeenAt83DegIsTheSensors) {
  // Rows 58-67 from 10 cm up: 0.87-1.0 m away, seen at 83-84 deg.
  EXPECT_TRUE(edgeOnStrip(tableRows(0.1, 58, 68)));
}

TEST(ViewArtefacts, ATableSeenAsFlatButWideInTheImageStays) {
  // The same rows and 38 more beyond: 0.87-2.9 m away, all past 82 deg.
  EXPECT_FALSE(edgeOnStrip(tableRows(0.1, 20, 68)));
}

TEST(ViewArtefacts, ANarrowFaceSeenAt60DegStays) {
  // Ten rows of the table from 0.6 m up, about 1 m away: 59 deg.
  EXPECT_FALSE(edgeOnStrip(tableRows(0.6, 340, 350)));
}

TEST(ViewArtefacts, NoSensorNoVerdict) {
  const PointCloud c = tableRows(0.1, 58, 68);
  std::vector<std::uint32_t> all(c.size());
  std::iota(all.begin(), all.end(), 0u);
  const edges::VoxelGrid grid(c, edges::CompactIndices(all), 0.005);
  edges::Plane table;
  table.voxels = {0, 1, 2, 3};
  EXPECT_FALSE(edges::isEdgeOnStrip(grid, table, {}, {}));
}

}  // namespace
}  // namespace seamline
