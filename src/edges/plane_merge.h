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

// Several clouds, each with its sensor: every plane is oriented by a vote of
// its points, each towards the sensor that saw it (views sorted by begin, as
// in PointCloud::views). Planes through every viewpoint are guessed as above.
void orientPlanesByViews(const VoxelGrid& grid, const CompactIndices& kept, std::vector<Plane>& planes,
                         const std::vector<PointCloud::View>& views, double on_plane_distance);

// Clouds without a usable viewpoint (a world frame with the origin on the
// table): the sides come from the data. The support (the plane with the most
// voxels) faces the side where the other planes stand, planes parallel to it
// face the same way, and a face standing on an oriented plane faces the side
// where that plane's points continue next to their line (behind a part's face
// is the part, which hides the support). Faces with no such support keep the
// guess of orientPlanes and oriented_by_viewpoint false. `near` is the band
// around a line, `threshold` the inlier distance.
void orientPlanesFromData(const VoxelGrid& grid, std::vector<Plane>& planes, double near, double threshold);

// Step 4: merges planes that are parallel, coincident and cover the same
// footprint (the slices noise makes of one surface). Two faces of a thin plate
// are parallel and close too, but face opposite ways or do not overlap.
std::vector<Plane> mergePlanes(const VoxelGrid& grid, std::vector<Plane> planes, const MergeParams& params);

// Fraction of `small`'s voxels whose cell, in `big`'s plane coordinates, `big` also occupies.
double footprintOverlap(const VoxelGrid& grid, const Plane& big, const Plane& small);

}  // namespace seamline::edges
