#pragma once
// Where a picked point snaps to: the corners of a detection and the endpoints
// of its lines (the calibration's control points are such features: the robot
// touches a corner, the operator clicks it in the cloud).
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "edit/line_set.h"

namespace seamline::edit {

struct SnapTarget {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::string what;  // "corner 2", "line 7 start"
};

std::vector<SnapTarget> snapTargets(const std::vector<Eigen::Vector3d>& corners, const LineSet& lines);
// The target nearest to `p` within `max_distance` (m), corners first on a tie.
std::optional<SnapTarget> nearestTarget(const Eigen::Vector3d& p, const std::vector<SnapTarget>& targets,
                                        double max_distance);

}  // namespace seamline::edit
