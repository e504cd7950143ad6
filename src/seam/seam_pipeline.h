#pragma once
// Colour-marked seams (method B): mask -> blob -> ordering -> smoothing spline ->
// frames, as stages that can also re-run one by one (the workbench's colour tool).
#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/oriented_path.h"
#include "core/progress.h"
#include "core/types.h"
#include "seam/path_ordering.h"
#include "seam/smoothing_spline.h"

namespace seamline::seam {

using SeamStage = seamline::SeamStage;

// Every stage's output is kept, for display and for re-running from any stage.
struct SeamResult {
  bool complete = false;            // every stage has run (rerunSeamPipeline needs it)
  std::vector<std::uint8_t> mask;   // Mask: 1 for each point of the marker's colour
  std::vector<std::uint32_t> blob;  // Blobs: the chosen blob's point indices
  std::size_t blobs_found = 0;
  OrderedPoints ordered;                                    // Ordering: the backbone and the points along it
  SmoothingSpline spline;                                   // Spline
  std::vector<OrientedPoint> path;                          // Frames
  double marker_width = 0;                                  // m, estimated from the spread across the stroke
  bool closed = false;                                      // a closed loop: the path ends where it starts
  std::vector<std::pair<std::string, std::size_t>> counts;  // points after each stage
  std::vector<std::pair<std::string, double>> timings_ms;
  double total_ms = 0;
};

// Throws Error (no colour, nothing in the colour range, too few points) or CancelledError.
SeamResult extractSeam(const PointCloud& cloud, const SeamParams& params, Progress* progress = nullptr);

// Re-runs `from` and every later stage on a complete result of the same cloud
// (an incomplete one is run from the start); equal to extractSeam with `params`
// when `from` is at most firstAffectedSeamStage(old params, params). Strong
// guarantee: on an exception `result` is unchanged.
void rerunSeamPipeline(const PointCloud& cloud, const SeamParams& params, SeamStage from, SeamResult& result,
                       Progress* progress = nullptr);

// The torch orientation at a path point as a quaternion (w, x, y, z): x along the
// tangent, z against the surface normal (the torch points into the seam).
Eigen::Vector4d torchQuaternion(const OrientedPoint& p);

}  // namespace seamline::seam
