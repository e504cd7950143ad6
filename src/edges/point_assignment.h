#pragma once
#include <vector>

#include "core/progress.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// The one full-resolution pass: every kept point joins the nearest plane among
// those of its voxel and the 26 around it, if within `threshold`; each plane is
// then refit from its points (`refits` times), and gets its inliers, centroid,
// axis-aligned limits and rms. Planes left with fewer than 10 points are dropped.
// Polls `progress` (may be null) for a cancel: a pass over 10 M points takes seconds.
// The points of `blocked` voxels (weld metal taken out of the planes) join none.
void assignPoints(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                  std::vector<Plane>& planes, double threshold, int refits, const Progress* progress = nullptr,
                  const std::vector<std::uint32_t>* blocked = nullptr);

}  // namespace seamline::edges
