#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <tuple>

#include "edges/compact_indices.h"
#include "edges/edge_pipeline.h"
#include "edges/passthrough.h"
#include "edges/voxel_grid.h"

namespace seamline {
namespace {

// A floor and a wall sampled row by row, as a scan is.
PointCloud scannedCorner() {
  PointCloud c;
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 0.0005);
  for (double a = 0; a <= 0.3; a += 0.001)
    for (double b = 0; b <= 0.3; b += 0.001) c.points.emplace_back(float(a), float(b), float(g(rng)));
  for (double a = 0; a <= 0.3; a += 0.001)
    for (double z = 0.001; z <= 0.15; z += 0.001) c.points.emplace_back(float(a), 0.3f + float(g(rng)), float(z));
  c.width = static_cast<std::uint32_t>(c.size());
  c.sensor_origin = Eigen::Vector3f(0.15f, -0.4f, 0.5f);
  return c;
}

// Every kept point's voxel is the cell its coordinates fall in.
void expectEachPointInItsVoxel(const PointCloud& cloud, const std::vector<std::uint32_t>& kept,
                               const edges::VoxelGrid& grid) {
  ASSERT_EQ(grid.pointVoxel().size(), kept.size());
  const Eigen::Vector3d ref = grid.reference();
  std::size_t wrong = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Eigen::Vector3d rel = (cloud.points[kept[k]].cast<double>() - ref) / grid.voxelSize();
    const auto& cell = grid.cell(grid.pointVoxel()[k]);
    for (int a = 0; a < 3; ++a) wrong += static_cast<int>(std::floor(rel[a])) != cell[a];
  }
  EXPECT_EQ(wrong, 0u);
}

std::vector<std::uint32_t> allPoints(const PointCloud& cloud) {
  std::vector<std::uint32_t> kept(cloud.size());
  std::iota(kept.begin(), kept.end(), 0u);
  return kept;
}

TEST(CompactIndices, ScanOrderIsStoredInTwoBytesAPoint) {
  const PointCloud cloud = scannedCorner();
  const auto kept = allPoints(cloud);
  const edges::VoxelGrid grid(cloud, kept, 0.005);
  EXPECT_TRUE(grid.pointVoxel().compact());
  EXPECT_LT(grid.pointVoxel().bytes(), kept.size() * 3);
  expectEachPointInItsVoxel(cloud, kept, grid);
}

TEST(CompactIndices, ACloudInNoScanOrderIsStoredPlainlyAndStaysRight) {
  PointCloud cloud = scannedCorner();
  std::mt19937 rng(9);
  std::shuffle(cloud.points.begin(), cloud.points.end(), rng);
  const auto kept = allPoints(cloud);
  const edges::VoxelGrid grid(cloud, kept, 0.0015);  // more voxels than 16 bits span
  ASSERT_GT(grid.size(), 40000u);
  EXPECT_FALSE(grid.pointVoxel().compact());
  expectEachPointInItsVoxel(cloud, kept, grid);
}

TEST(CompactIndices, AFarEntryPutsOnlyItsBlockAside) {
  edges::CompactIndices v;
  std::vector<std::uint32_t> truth;
  for (std::uint32_t k = 0; k < 1000; ++k) truth.push_back(k / 3);
  truth.push_back(100000);  // 99 667 past its block's first: beyond 16 bits
  for (std::uint32_t k = 0; k < 6000; ++k) truth.push_back(5 + k % 7);
  v.reserve(truth.size());
  for (std::uint32_t x : truth) v.push_back(x);
  EXPECT_TRUE(v.compact());
  EXPECT_EQ(v.sideBlocks(), 1u);
  ASSERT_EQ(v.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) EXPECT_EQ(v[k], truth[k]) << k;
}

// Side blocks among ordinary ones, each read at its own place on the side.
TEST(CompactIndices, SeveralSideBlocksAmongOrdinaryOnes) {
  std::vector<std::uint32_t> truth;
  for (std::uint32_t k = 0; k < 100000; ++k) truth.push_back(k % 4000 == 3999 ? 2000000000u - k : 7 * k);
  const edges::CompactIndices v(truth);
  EXPECT_TRUE(v.compact());        // 25 blocks of 391 on the side: under one in eight
  EXPECT_EQ(v.sideBlocks(), 25u);  // one block of 256 for each far entry
  EXPECT_LT(v.bytes(), truth.size() * 3);
  EXPECT_EQ(v.toVector(), truth);
}

TEST(CompactIndices, NegativeDifferencesInsideABlock) {
  const std::vector<std::uint32_t> truth = {40000, 39990, 7233, 40000 + 32767, 40000 - 32768, 0, 12, 40000};
  const edges::CompactIndices v(truth);
  EXPECT_EQ(v.toVector(), truth);
  std::vector<std::uint32_t> many;
  for (std::uint32_t k = 0; k < 100; ++k) many.insert(many.end(), truth.begin(), truth.end());
  EXPECT_EQ(edges::CompactIndices(many).toVector(), many);
}

// The kept points of a scan in 2 bytes each, exactly the points a plain list
// would hold, with NaN pixels and a pass-through box cutting rows.
TEST(CompactIndices, KeptPointsOfAScanAreCompactAndExact) {
  PointCloud cloud = scannedCorner();
  for (std::size_t i = 0; i < cloud.size(); i += 97) cloud.points[i].x() = std::numeric_limits<float>::quiet_NaN();
  PassThroughParams box;
  box.enabled = true;
  box.x = {0.05, 0.1};  // about a sixth of each row
  const edges::CompactIndices kept = edges::passThrough(cloud, box, Eigen::Vector3d::Zero());
  std::vector<std::uint32_t> truth;
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    const float x = cloud.points[i].x();
    if (std::isfinite(x) && double(x) >= 0.05 && double(x) <= 0.1) truth.push_back(i);
  }
  // The box keeps a band of the floor and one of the wall: one far jump.
  EXPECT_TRUE(kept.compact());
  EXPECT_EQ(kept.sideBlocks(), 1u);
  EXPECT_EQ(kept.toVector(), truth);
  EXPECT_LT(kept.bytes(), truth.size() * 3);
  // Kept points far apart (a few across a huge cloud) in every block: plain.
  std::vector<std::uint32_t> sparse;
  for (std::uint32_t i = 0; i < 100000; ++i) sparse.push_back(i * 20000u);
  const edges::CompactIndices wide(sparse);
  EXPECT_FALSE(wide.compact());
  EXPECT_EQ(wide.toVector(), sparse);
  EXPECT_EQ(*std::lower_bound(kept.begin(), kept.end(), truth[truth.size() / 2]), truth[truth.size() / 2]);
}

// Each voxel's neighbours are exactly the occupied cells of the 26 around it,
// of its own capture, each once: compared with a search of every cell.
void expectNeighboursAreTheOccupiedCellsAround(const edges::VoxelGrid& grid) {
  std::map<std::tuple<int, int, int, std::uint32_t>, std::uint32_t> cells;
  for (std::uint32_t v = 0; v < grid.size(); ++v) {
    const auto& c = grid.cell(v);
    cells[{c[0], c[1], c[2], grid.view(v)}] = v;
  }
  std::size_t wrong = 0, links = 0;
  for (std::uint32_t v = 0; v < grid.size(); ++v) {
    std::vector<std::uint32_t> truth, found(grid.neighboursBegin(v), grid.neighboursEnd(v));
    const auto& c = grid.cell(v);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz, grid.view(v)});
          if ((dx || dy || dz) && it != cells.end()) truth.push_back(it->second);
        }
    std::sort(truth.begin(), truth.end());
    std::sort(found.begin(), found.end());
    wrong += found != truth;
    links += found.size();
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(links, 8 * grid.size());  // a surface: most voxels have 8 or more
}

TEST(VoxelGrid, NeighboursAreTheOccupiedCellsAround) {
  PointCloud cloud = scannedCorner();
  // A tilted, wavy sheet below the origin: neighbours in every direction,
  // negative cells, and columns holding several voxels.
  for (double a = -0.1; a <= 0.1; a += 0.0015)
    for (double b = -0.1; b <= 0.1; b += 0.0015)
      cloud.points.emplace_back(float(a), float(b), float(-0.05 + 0.3 * a + 0.01 * std::sin(60 * b)));
  const std::vector<std::uint32_t> all = allPoints(cloud);
  const edges::CompactIndices kept(all);
  const edges::VoxelGrid grid(cloud, kept, 0.004);
  expectNeighboursAreTheOccupiedCellsAround(grid);
  // Two captures of the same surfaces: voxels of one are never the other's neighbours.
  PointCloud twice = cloud;
  twice.points.insert(twice.points.end(), cloud.points.begin(), cloud.points.end());
  const std::vector<std::uint32_t> begins = {0u, static_cast<std::uint32_t>(cloud.size())};
  const edges::CompactIndices keptTwice(allPoints(twice));
  const edges::VoxelGrid split(twice, keptTwice, 0.004, nullptr, &begins);
  ASSERT_TRUE(split.splitByView());
  EXPECT_EQ(split.size(), 2 * grid.size());
  expectNeighboursAreTheOccupiedCellsAround(split);
}

// The view labels its drawn points and answers "which plane is this point
// on" by walking and searching the planes' inliers: they must ascend.
TEST(EdgePipeline, EveryPlanesInliersAscend) {
  PointCloud cloud = scannedCorner();
  for (int shuffled = 0; shuffled < 2; ++shuffled) {
    if (shuffled) std::shuffle(cloud.points.begin(), cloud.points.end(), std::mt19937(2));
    const EdgeConfig config;
    const edges::EdgeResult r = edges::runEdgePipeline(cloud, config);
    ASSERT_GE(r.planes.size(), 2u);
    for (const auto& p : r.planes) EXPECT_TRUE(std::is_sorted(p.inliers.begin(), p.inliers.end())) << p.id;
  }
}

}  // namespace
}  // namespace seamline
