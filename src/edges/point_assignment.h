#pragma once
#include <vector>

#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// The one full-resolution pass: every kept point joins the nearest plane among
// those of its voxel and the 26 around it, if within `threshold`; each plane is
// then refit from its points (`refits` times), and gets its inliers, centroid,
// axis-aligned limits and rms. Planes left with fewer than 10 points are dropped.
void assignPoints(const PointCloud& cloud, const std::vector<std::uint32_t>& kept, const VoxelGrid& grid,
                  std::vector<Plane>& planes, double threshold, int refits);

}  // namespace seamline::edges
