#pragma once
// Compares detected lines with the simulator's truth (test and benchmark helper).
#include <string>
#include <vector>

#include "core/config.h"
#include "edges/edge_types.h"
#include "seam/smoothing_spline.h"
#include "sim/simulator.h"

namespace seamline::testing {

struct SeamMatch {
  bool found = false;
  double angle_deg = 0;    // between the true and the detected direction
  double position_mm = 0;  // true seam's midpoint to the detected line
  double endpoint_mm = 0;  // worse of the two true endpoints to the detected ones
  int line = -1;
};

struct SceneScore {
  std::vector<SeamMatch> seams;  // one per visible true weld seam
  int extra_concave = 0;         // detected concave lines that match no true concave edge
  std::string describe() const;
};

// Distance from q to a polyline (a true marker centreline).
double distanceToPolyline(const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& line);

// The thesis' ordering redone as the reference: the colour-masked points sorted
// by their y coordinate, then the same smoothing spline (1 cm knots, GCV).
seam::SmoothingSpline thesisSortedSpline(const PointCloud& cloud, const SeamParams& params);

// The strict score of the real-parts scenes (issue 22): every reported seam
// (a line of any joint kind but outside_corner) must be one of the true
// concave edges (within 2 deg and 3 mm of it, overlapping half of it): the
// others are extra; each counted true seam gets its best such line, with its
// joint kind and fit-up.
struct StrictMatch {
  SeamMatch geometry;
  bool type_right = false;
  double gap_error_mm = 0, weld_metal_mm = 0;
  int tacks = 0, lines_on_it = 0;  // lines_on_it: reported lines that match this seam (one per root)
};
struct StrictScore {
  std::vector<StrictMatch> seams;  // one per counted true seam
  int extra = 0;                   // reported seams matching no true concave edge
  std::string describe() const;
};
StrictScore scoreSeamsStrictly(const sim::Truth& truth, const std::vector<edges::EdgeLine>& lines,
                               double min_visible = 0.5);

// A true edge counts when at least `min_visible` of it is seen and its seen
// part is at least 5 cm long.
SceneScore scoreEdges(const sim::Truth& truth, const std::vector<edges::EdgeLine>& lines, double min_visible = 0.5);

}  // namespace seamline::testing
