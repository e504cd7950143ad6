#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "core/errors.h"
#include "core/grid_key.h"
#include "edges/compact_indices.h"
#include "edges/voxel_numbering.h"

namespace seamline {
namespace {

// Rows of a scan over a wavy floor and a wall: rows revisit the voxels of the
// rows before them, so ranges of points share voxels (the merge's case).
PointCloud scannedRows(std::size_t rows, std::size_t columns, std::uint32_t seed) {
  PointCloud c;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 0.0008);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t k = 0; k < columns; ++k) {
      const double x = -0.3 + 0.6 * double(k) / double(columns), y = -0.2 + 0.4 * double(r) / double(rows);
      const double z = x > 0.1 ? 0.05 + (x - 0.1) * 3 : 0.01 * std::sin(40 * y);  // a floor, then a wall
      c.points.emplace_back(float(x), float(y), float(z + noise(rng)));
    }
  c.width = static_cast<std::uint32_t>(columns);
  c.height = static_cast<std::uint32_t>(rows);
  return c;
}

// The numbering by definition: one pass in point order, a voxel numbered when
// first met.
edges::VoxelNumbering numberedInOrder(const PointCloud& cloud, const std::vector<std::uint32_t>& kept,
                                      const Eigen::Vector3d& reference, double size,
                                      const std::vector<std::uint32_t>& begins) {
  edges::VoxelNumbering out;
  std::map<std::pair<std::uint64_t, std::uint32_t>, std::uint32_t> seen;
  for (std::uint32_t index : kept) {
    std::uint32_t view = 0;
    while (view + 1 < begins.size() && index >= begins[view + 1]) ++view;
    const Eigen::Vector3d rel = (cloud.points[index].cast<double>() - reference) / size;
    const std::uint64_t key = packCellKey(static_cast<std::uint64_t>(std::floor(rel.x()) + kCellKeyBias),
                                          static_cast<std::uint64_t>(std::floor(rel.y()) + kCellKeyBias),
                                          static_cast<std::uint64_t>(std::floor(rel.z()) + kCellKeyBias));
    const auto [it, fresh] = seen.insert({{key, view}, static_cast<std::uint32_t>(out.keys.size())});
    if (fresh) {
      out.keys.push_back(key);
      out.views.push_back(view);
    }
    out.point_voxel.push_back(it->second);
  }
  if (std::all_of(out.views.begin(), out.views.end(), [](std::uint32_t v) { return v == 0; })) out.views.clear();
  return out;
}

// The voxels are numbered on all cores in ranges, then merged: the result must
// be the one-pass numbering, whatever the number of cores (which decides the
// ranges), with one capture or several.
TEST(VoxelNumbering, IsTheFirstSeenOrderOnAnyNumberOfCores) {
  PointCloud cloud = scannedRows(620, 500, 3);
  std::vector<std::uint32_t> kept;
  for (std::uint32_t k = 0; k < cloud.size(); ++k)
    if (k % 7 != 3) kept.push_back(k);  // gaps, as NaN pixels leave
  ASSERT_GE(kept.size(), 4u << 16);     // four ranges of 64 k points on four threads
  const edges::CompactIndices compact(kept);
  const Eigen::Vector3d reference = cloud.points[kept.front()].cast<double>();
  // One capture, two, four, and four of which one is empty.
  const std::vector<std::vector<std::uint32_t>> captures = {
      {}, {0u, 120000u}, {0u, 70000u, 150000u, 230000u}, {0u, 70000u, 70000u, 230000u}};
  // Restores the number of threads however the test ends.
  struct Threads {
    int cores = omp_get_max_threads();
    ~Threads() { omp_set_num_threads(cores); }
  } restore;
  for (const auto& begins : captures) {
    const edges::VoxelNumbering truth = numberedInOrder(cloud, kept, reference, 0.004, begins);
    ASSERT_GT(truth.keys.size(), 10000u);
    for (int threads : {1, 2, 3, 4}) {
      omp_set_num_threads(threads);
      const edges::VoxelNumbering got =
          edges::numberVoxels(cloud, compact, reference, 0.004, begins.empty() ? nullptr : &begins, nullptr);
      EXPECT_EQ(got.keys, truth.keys) << threads << " threads, " << begins.size() << " captures";
      EXPECT_EQ(got.views, truth.views) << threads << " threads, " << begins.size() << " captures";
      EXPECT_EQ(got.point_voxel, truth.point_voxel) << threads << " threads, " << begins.size() << " captures";
    }
  }
}

TEST(VoxelNumbering, ACancelledRunThrows) {
  const PointCloud cloud = scannedRows(300, 500, 4);
  std::vector<std::uint32_t> kept(cloud.size());
  for (std::uint32_t k = 0; k < kept.size(); ++k) kept[k] = k;
  Progress progress;
  progress.cancel();
  EXPECT_THROW(edges::numberVoxels(cloud, edges::CompactIndices(kept), cloud.points[0].cast<double>(), 0.004, nullptr,
                                   &progress),
               CancelledError);
}

// The list built on all cores holds what appending gives, in the same form.
TEST(CompactIndices, FromValuesEqualsAppendingOneByOne) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::uint32_t> step(0, 6), far(100000, 2000000), any(0, 1u << 30);
  auto check = [](const std::vector<std::uint32_t>& values, const char* what) {
    edges::CompactIndices appended;
    for (std::uint32_t v : values) appended.push_back(v);
    const edges::CompactIndices built = edges::CompactIndices::fromValues(values);
    EXPECT_EQ(built.toVector(), values) << what;
    EXPECT_EQ(built.compact(), appended.compact()) << what;
    EXPECT_EQ(built.sideBlocks(), appended.sideBlocks()) << what;
  };
  check({}, "empty");
  std::vector<std::uint32_t> scan;
  for (std::uint32_t v = 0; scan.size() < 100001; v += step(rng)) scan.push_back(v);
  check(scan, "scan order");
  // A few far jumps (a pass-through box's two regions), the last in the short last block.
  std::vector<std::uint32_t> jumps = scan;
  for (std::size_t k : {std::size_t(300), std::size_t(5000), std::size_t(70000), std::size_t(99990)})
    jumps[k] += far(rng);
  check(jumps, "far entries");
  // Far entries in every block: the list goes plain at the entry the test trips on.
  std::vector<std::uint32_t> random(50000);
  for (auto& v : random) v = any(rng);
  check(random, "no order");
  // Around the widening test (more than 16 whole blocks aside before the one
  // going aside): 16 and 17 stay compact, 18 go plain at the 18th, 40 too.
  for (std::size_t aside : {std::size_t(16), std::size_t(17), std::size_t(18), std::size_t(40)}) {
    std::vector<std::uint32_t> some = scan;
    for (std::size_t b = 0; b < aside; ++b) some[b * edges::CompactIndices::kBlock * 3 + 7] += far(rng);
    check(some, "blocks aside");
  }
}

}  // namespace
}  // namespace seamline
