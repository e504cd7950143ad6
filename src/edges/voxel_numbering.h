#pragma once
// The voxels of a list of points, numbered in the order the points first meet
// them. Every later stage visits voxels by number, so this numbering fixes the
// results; it is computed on all cores and is the same on any number of them.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "core/types.h"
#include "edges/compact_indices.h"

namespace seamline::edges {

struct VoxelNumbering {
  std::vector<std::uint64_t> keys;         // per voxel: its cell's key (core/grid_key.h's packCellKey)
  std::vector<std::uint32_t> views;        // per voxel: its capture; empty when all are capture 0's
  std::vector<std::uint32_t> point_voxel;  // per entry of `indices`: its voxel
};

// Cells of side `voxel_size` counted from `reference`; every point lies within
// 2^20 - 2 cells of it (checkCellRange). With `view_begins` (the first cloud
// index of each capture, ascending; `indices` ascend) of more than one capture,
// each capture's points get cells of their own. Polls `progress` (may be null):
// throws CancelledError.
VoxelNumbering numberVoxels(const PointCloud& cloud, const CompactIndices& indices, const Eigen::Vector3d& reference,
                            double voxel_size, const std::vector<std::uint32_t>* view_begins, const Progress* progress);

}  // namespace seamline::edges
