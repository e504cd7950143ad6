#pragma once
// The literal step 3 of method A with PCL: SACSegmentation on the whole
// remainder, again and again, and StatisticalOutlierRemoval on each plane.
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::bench {

struct ReferenceParams {
  double distance_threshold = 0.005;  // m, as ours
  int max_iterations = 1000;
  int min_plane_points = 500;   // method D's minimum
  double stop_fraction = 0.01;  // stop when less than this of the cloud is left
  int sor_mean_k = 50;
  double sor_stddev = 1.0;
};

// Planes with model, inliers and (for our line stage) voxels of `grid`.
std::vector<edges::Plane> referencePlanes(const PointCloud& cloud, const ReferenceParams& params,
                                          const edges::VoxelGrid& grid, const edges::CompactIndices& kept);

// What a PCL user who knows PCL writes: the same loop after a pcl::VoxelGrid of
// `leaf` (the input of the timing, `*ms`, is the kept points; the mapping back
// to full resolution for the scoring is not timed).
std::vector<edges::Plane> pclUserPlanes(const PointCloud& cloud, const ReferenceParams& params, double leaf,
                                        const edges::VoxelGrid& grid, const edges::CompactIndices& kept, double* ms);

}  // namespace seamline::bench
