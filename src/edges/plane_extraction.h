#pragma once
#include <vector>

#include "core/config.h"
#include "core/progress.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// Step 3 of method A on the voxel grid: repeatedly the best of `hypotheses`
// locally sampled planes (scored on a random subset of the remaining voxels),
// refit by least squares, stripped of inliers not connected to a large enough
// component (the outlier removal), and removed from the pool. Fills `model`,
// `voxels`, `area` and `rms` of each plane; deterministic for a given seed.
// With `sensors` (one per capture) and a grid split by capture, a plane takes
// only voxels whose sensor lies on one side of it: a surface is seen from its
// free side, so the two faces of a thin plate are two planes.
std::vector<Plane> extractPlanes(const VoxelGrid& grid, const PlaneParams& params, const OutlierParams& outliers,
                                 Progress* progress = nullptr, const ViewSensors* sensors = nullptr);

// Area of a set of voxels lying on a plane with the given normal, m^2.
double voxelArea(std::size_t voxels, double voxel_size, const Eigen::Vector3d& normal);

// Least-squares refit of a plane from its voxels' moments.
PlaneFit refitFromVoxels(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels);

}  // namespace seamline::edges
