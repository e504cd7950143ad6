#pragma once
// Which detected line is "the same seam" as one found before. Line ids are
// positions and change on every run; what the workbench keeps about a line
// (kept flag, selection, edits) keys on its uid, carried over by this match.
#include <vector>

#include "edges/edge_types.h"

namespace seamline::edges {

struct LineMatchParams {
  double max_angle_deg = 5.0;  // deg between the lines' directions, and between their planes' normals
  double max_distance = 0.01;  // m between the lines, and between their planes at the line
};

// For each line of `after`, the index of the line of `before` that is the same
// seam, or -1. The same seam: both pairs of planes agree (normals and offsets,
// either order), the lines are nearly collinear and their segments overlap.
// One to one; the closest pairs are matched first.
std::vector<int> matchLines(const std::vector<EdgeLine>& before, const std::vector<Plane>& before_planes,
                            const std::vector<EdgeLine>& after, const std::vector<Plane>& after_planes,
                            const LineMatchParams& params);

// Gives each line of `after` the uid of its match in `before`, and the new ones
// next_uid, next_uid + 1, ...
void carryLineUids(const std::vector<EdgeLine>& before, const std::vector<Plane>& before_planes,
                   std::vector<EdgeLine>& after, const std::vector<Plane>& after_planes, const LineMatchParams& params,
                   int& next_uid);

}  // namespace seamline::edges
