#pragma once
// What kind of joint each seam is, and how sure the engine is of it
// (docs/edge-pipeline.md, "Joints, fit-up and confidence").
#include <vector>

#include "edges/edge_types.h"

namespace seamline::edges {

struct ClassifyParams {
  double lap_min_step = 0.003;  // m: lines.lap_min_step
  double lap_max_step = 0.025;  // m: lines.lap_max_step
  double threshold = 0.005;     // m: planes.distance_threshold
  int min_points = 8;           // adjacency.min_points
};

// Butt and lap seams found between plates keep their kind. Of the intersection
// lines: convex is an outside corner; concave is a groove when both planes are
// bevels (each has a convex edge with a plane facing within 30 deg of the
// seam's bisector: the plates' tops), a lap when one plane is a plate's edge
// face (a convex edge with a plane parallel to the other plane, in front of it
// by a plate's thickness, lap_min_step to lap_max_step), an inside corner when
// it runs into a corner of three planes whose three seams are all concave, and
// a fillet (a T joint) otherwise. Sets `confidence` (0-1): the share of the
// seam where both faces are seen, times 0.5 for each face whose free side is a
// guess, times how far the faces' rms stays under 1.5 thresholds, times the
// support against twice adjacency.min_points.
void classifyJoints(std::vector<EdgeLine>& lines, const std::vector<Plane>& planes, const std::vector<Corner>& corners,
                    const ClassifyParams& params);

}  // namespace seamline::edges
