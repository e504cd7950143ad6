#pragma once
// Butt and lap seams (docs/edge-pipeline.md, "Butt and lap joints"): two
// parallel plates side by side have no intersection line; their seam is found
// from their boundaries facing each other.
#include <vector>

#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

struct PlateJointParams {
  double max_opening = 0.01;    // m: boundaries at most this far apart (lines.max_root_opening)
  double lap_min_step = 0.003;  // m: a step beyond this is a lap, within it a butt joint's high-low
  double max_step = 0.025;      // m: a lap's upper plate at most this thick (a block on a plate is a T)
  double max_angle_deg = 10;    // the two plates' normals
  double min_length = 0.02;     // m
  double max_gap = 0.015;       // m: along the seam
  int min_points = 8;           // boundary voxels of each plate
};

// For every pair of parallel planes facing the same way whose boundaries run
// side by side: each boundary's position (where the plate's points end, from
// their density: unbiased by the sensor's noise), the seam and its fit-up.
// Butt: the centre line between the two edges, gap = their distance, high_low =
// the step between the plates there. Lap (a step over lap_min_step): the upper
// plate's edge on the lower plate. Lines are concave (weld candidates), ids unset.
// A plane three times the area of every other is the background (the table the
// parts stand on): it makes no butt or lap seams.
// `kept`: the grid's points (the indices it was built from).
std::vector<EdgeLine> findPlateJoints(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                                      const std::vector<Plane>& planes, const PlateJointParams& params);

// A lap found both ways (the upper plate's edge face is a plane of its own, so
// its line with the lower plate is an intersection line too): the boundary line
// is kept (measured on both plates' tops, not on the narrow edge face's tilted
// fit). Drops the intersection lines that duplicate one.
void mergeLapDuplicates(std::vector<EdgeLine>& intersection, std::vector<EdgeLine>& boundary, double distance,
                        double angle_deg);

}  // namespace seamline::edges
