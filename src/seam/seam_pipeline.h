#pragma once
// Colour-marked seams (method B): mask -> blob -> ordering -> smoothing spline ->
// frames. The CLI (and later the GUI's live preview) call this one function.
#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/progress.h"
#include "core/types.h"
#include "seam/smoothing_spline.h"

namespace seamline::seam {

struct PathPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();  // unit, along the path
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit surface normal, towards the sensor, orthogonal to the tangent
};

struct SeamResult {
  std::vector<PathPoint> path;
  SmoothingSpline spline;
  double marker_width = 0;  // m, estimated from the spread across the stroke
  bool closed = false;      // a closed loop: the path ends where it starts
  std::vector<std::pair<std::string, std::size_t>> counts;  // points after each stage
  std::vector<std::pair<std::string, double>> timings_ms;
  double total_ms = 0;
};

// Throws Error (no colour, nothing in the colour range, too few points) or CancelledError.
SeamResult extractSeam(const PointCloud& cloud, const SeamParams& params, Progress* progress = nullptr);

// The torch orientation at a path point as a quaternion (w, x, y, z): x along the
// tangent, z against the surface normal (the torch points into the seam).
Eigen::Vector4d torchQuaternion(const PathPoint& p);

}  // namespace seamline::seam
