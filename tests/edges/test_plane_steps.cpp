// A plane laid across a step (edges/plane_steps.h): two stacked plates' tops
// 8 mm apart split in two; one plate, flat or bent, and a scanner's interleaved
// bands do not.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include "edges/plane_steps.h"
#include "edges/voxel_grid.h"

namespace seamline {
namespace {

// A 200 x 200 mm surface z = height(x, y), sampled every 1.5 mm with `sigma` of noise.
PointCloud surface(const std::function<double(double, double)>& height, double sigma = 0.001) {
  PointCloud c;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, sigma);
  for (double x = -0.1; x < 0.1; x += 0.0015)
    for (double y = -0.1; y < 0.1; y += 0.0015)
      c.points.emplace_back(float(x), float(y), float(height(x, y) + noise(rng)));
  c.width = static_cast<std::uint32_t>(c.size());
  return c;
}

// The voxels of the smaller side, for a plane tilted 2 deg about y (as RANSAC
// holds two tops 8 mm apart over 200 mm).
std::vector<std::uint32_t> acrossAStep(const PointCloud& cloud, edges::VoxelGrid& grid) {
  // (5 mm threshold, min_area 0.002 m^2)
  std::vector<std::uint32_t> all(cloud.size());
  std::iota(all.begin(), all.end(), 0u);
  grid = edges::VoxelGrid(cloud, edges::CompactIndices(all), 0.005);
  std::vector<std::uint32_t> voxels(grid.size());
  std::iota(voxels.begin(), voxels.end(), 0u);
  const double tilt = 2 * M_PI / 180;
  edges::StepSplitParams p;
  p.min_voxels = 80;  // 0.002 m^2 of 5 mm voxels
  return edges::voxelsAcrossAStep(grid, voxels, Eigen::Vector3d(-std::sin(tilt), 0, std::cos(tilt)), p);
}

TEST(PlaneSteps, TwoStackedTopsSplitAtTheStep) {
  // The upper plate covers x > 0.03: the smaller side, 8 mm up.
  const PointCloud cloud = surface([](double x, double) { return x > 0.03 ? 0.008 : 0.0; });
  edges::VoxelGrid grid;
  const std::vector<std::uint32_t> upper = acrossAStep(cloud, grid);
  ASSERT_GT(upper.size(), 400u);
  for (std::uint32_t v : upper) EXPECT_GT(grid.centroid(v).x(), 0.02) << "voxel " << v;
  EXPECT_LT(upper.size(), grid.size() / 2);
}

TEST(PlaneSteps, AFlatPlateIsOne) {
  edges::VoxelGrid grid;
  EXPECT_TRUE(acrossAStep(surface([](double, double) { return 0.0; }), grid).empty());
}

TEST(PlaneSteps, ABentPlateIsOne) {
  // Welded plates warp: 10 deg of bend along x = 0, 18 mm of rise over 100 mm:
  // heights spread evenly, never two groups.
  edges::VoxelGrid grid;
  EXPECT_TRUE(
      acrossAStep(surface([](double x, double) { return x > 0 ? x * std::tan(10 * M_PI / 180) : 0.0; }), grid).empty());
}

TEST(PlaneSteps, InterleavedBandsAreNoStep) {
  // Bands 20 mm wide alternating 8 mm up and down (a rotating scanner's rings
  // on a far wall): two heights, but neither side is one piece.
  edges::VoxelGrid grid;
  EXPECT_TRUE(
      acrossAStep(surface([](double x, double) { return int(std::floor(x / 0.02)) % 2 ? 0.008 : 0.0; }), grid).empty());
}

TEST(PlaneSteps, AStepUnderTheThresholdIsOne) {
  // 4.5 mm under a cleaner sensor (0.5 mm): two groups, but under
  // planes.distance_threshold (5 mm), one surface for the pipeline.
  edges::VoxelGrid grid;
  EXPECT_TRUE(acrossAStep(surface([](double x, double) { return x > 0.03 ? 0.0045 : 0.0; }, 0.0005), grid).empty());
}

TEST(PlaneSteps, NoiseThickerThanTheThresholdIsNoStep) {
  // 4 mm of noise on one flat plate (real scans have it): the halves of its
  // heights lie 6 mm apart, but each is as wide as that.
  edges::VoxelGrid grid;
  EXPECT_TRUE(acrossAStep(surface([](double, double) { return 0.0; }, 0.004), grid).empty());
}

}  // namespace
}  // namespace seamline
