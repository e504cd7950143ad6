#pragma once
#include <vector>

#include "core/config.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// Method D: where three pairwise adjacent, pairwise non-parallel planes meet,
// the corner is the intersection of the three planes, kept when it lies within
// max_distance of one segment of each of the three pairs.
std::vector<Corner> findCorners(const std::vector<Plane>& planes, const std::vector<EdgeLine>& lines,
                                const CornerParams& params);

// A seam that ends at a corner ends exactly there: near the corner its points
// are shared by three planes, so the trimmed segment stops a few mm short.
// Moves every endpoint of the corner's three pairs within `snap` of it.
void snapLinesToCorners(std::vector<EdgeLine>& lines, const std::vector<Corner>& corners, double snap);

// Distance from q to the segment a-b.
double distanceToSegment(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace seamline::edges
