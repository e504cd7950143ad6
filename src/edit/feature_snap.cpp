#include "edit/feature_snap.h"

namespace seamline::edit {

std::vector<SnapTarget> snapTargets(const std::vector<Eigen::Vector3d>& corners, const LineSet& lines) {
  std::vector<SnapTarget> out;
  for (std::size_t i = 0; i < corners.size(); ++i) out.push_back({corners[i], "corner " + std::to_string(i)});
  for (const auto& l : lines.lines()) {
    out.push_back({l.p0, "line " + std::to_string(l.uid) + " start"});
    out.push_back({l.p1, "line " + std::to_string(l.uid) + " end"});
  }
  return out;
}

std::optional<SnapTarget> nearestTarget(const Eigen::Vector3d& p, const std::vector<SnapTarget>& targets,
                                        double max_distance) {
  std::optional<SnapTarget> best;
  double best_d = max_distance;
  for (const auto& t : targets) {
    const double d = (t.point - p).norm();
    // Strictly nearer: the corners come first, so a line end on a corner yields the corner.
    if (d < best_d || (!best && d <= max_distance)) {
      best = t;
      best_d = d;
    }
  }
  return best;
}

}  // namespace seamline::edit
