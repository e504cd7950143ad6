#pragma once
#include <vector>

#include "core/config.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// Points each normal to the side of the viewpoint (free space). When the
// viewpoint lies on a plane (a cloud in a world frame), the side with more of
// the other planes' voxels is taken and oriented_by_viewpoint is set false.
void orientPlanes(const VoxelGrid& grid, std::vector<Plane>& planes, const Eigen::Vector3d& viewpoint,
                  double on_plane_distance);

// Step 4: merges planes that are parallel, coincident and cover the same
// footprint (the slices noise makes of one surface). Two faces of a thin plate
// are parallel and close too, but face opposite ways or do not overlap.
std::vector<Plane> mergePlanes(const VoxelGrid& grid, std::vector<Plane> planes, const MergeParams& params);

// Fraction of `small`'s voxels whose cell, in `big`'s plane coordinates, `big` also occupies.
double footprintOverlap(const VoxelGrid& grid, const Plane& big, const Plane& small);

}  // namespace seamline::edges
