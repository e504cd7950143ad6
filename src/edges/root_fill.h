#pragma once
// Weld metal and root radii between two faces (docs/edge-pipeline.md, "Weld
// metal at the root"): what fills the corner of a seam is neither a plane nor a
// seam of its own, the faces on either side of it still touch, and how far it
// reaches along them is the weld metal already there.
#include <cstdint>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "edges/edge_types.h"
#include "edges/intersection_lines.h"

namespace seamline::edges {

struct FillParams {
  double max_fill = 0.03;           // m: the widest fill bridged (adjacency.max_fill)
  double threshold = 0.005;         // m: planes.distance_threshold
  double min_plane_angle_deg = 20;  // lines.min_plane_angle_deg
  int min_points = 8;               // adjacency.min_points
};

// The plane index of each voxel (-1: none), planes in their order.
std::vector<std::int16_t> voxelLabels(const VoxelGrid& grid, const std::vector<Plane>& planes);

// Planes that lie in the concave corner of two other planes, along their line
// and within max_fill of it, facing neither (a fillet weld's face, a bead's
// flank, a facet of a root radius) are removed, and so are narrow strips
// joining two parallel planes at a slant (a step's edge smeared into a ramp by
// the sensor's correlation window, the step lower than max_fill); their voxels
// are returned, so that their points join no plane.
std::vector<std::uint32_t> removeRootFillPlanes(const VoxelGrid& grid, std::vector<Plane>& planes,
                                                const FillParams& params);
// Likewise cylinders lying along the line of two planes in their corner, of
// radius at most max_fill: a root pass, not a pipe.
std::vector<std::uint32_t> removeRootFillCylinders(const VoxelGrid& grid, const std::vector<Plane>& planes,
                                                   std::vector<FoundCylinder>& cylinders, const FillParams& params);

// The voxels of planes `a` and `b` within `reach` of their line that touch the
// other plane through fill: voxels of no plane, in front of both (the concave
// corner, within the threshold), holding at least `min_count` points (a surface
// sampled like theirs, not flying pixels). Free space joins nothing. Their
// positions along the line go to `ta` and `tb`. `mark` is scratch space, left all 0.
void joinThroughFill(const VoxelGrid& grid, const std::vector<std::int16_t>& label, int a, int b,
                     const std::vector<Plane>& planes, const Line3& line, double reach, double threshold,
                     double min_count, std::vector<std::uint8_t>& mark, std::vector<double>& ta,
                     std::vector<double>& tb);

struct RootMeasure {
  FitUp fitup;          // weld_metal and tacks
  double coverage = 0;  // share of the seam where both faces are seen within reach
};

// Along the seam [t0, t1] of `a` and `b`, in bins of `bin`: where each face's
// points begin (its inliers within 2 rms of it, nearest the root), and whether
// fill lies farther than `floor` (the sensor's own rounding of a sharp corner)
// from the root. Weld metal: the median of the larger start over the bins with
// fill, when the fill bulges out of the corner or is flat (a concave fill, the
// centre of its cross-section's circle out in the free space, is a rolled
// radius, not weld metal); tacks: short runs of such bins when they cover under
// 70 % of the seam.
// `kept`: the grid's points (the indices it was built from).
RootMeasure measureRoot(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                        const std::vector<std::int16_t>& label, const Plane& a, const Plane& b, const Line3& line,
                        double t0, double t1, double reach, double floor, double bin, double min_count);

// A fill voxel must hold this many points: a quarter of the planes' median voxel count.
double fillMinCount(const VoxelGrid& grid, const std::vector<Plane>& planes);

}  // namespace seamline::edges
