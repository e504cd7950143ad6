#include "edges/line_identity.h"
#include "core/angles.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace seamline::edges {

namespace {

const Plane* planeById(const std::vector<Plane>& planes, int id) {
  for (const auto& p : planes)
    if (p.id == id) return &p;
  return nullptr;
}

// Same plane near `at`: normals agree, and each plane passes close to the
// other's point at the line (offsets alone would mislead far from the origin).
bool samePlane(const Plane& a, const Plane& b, const Eigen::Vector3d& at, const LineMatchParams& p) {
  if (a.model.normal.dot(b.model.normal) < std::cos(p.max_angle_deg * kDeg)) return false;
  return std::abs(a.model.signedDistance(at) - b.model.signedDistance(at)) <= p.max_distance;
}

}  // namespace

std::vector<int> matchLines(const std::vector<EdgeLine>& before, const std::vector<Plane>& before_planes,
                            const std::vector<EdgeLine>& after, const std::vector<Plane>& after_planes,
                            const LineMatchParams& params) {
  // Candidate pairs with their distance; matched greedily, closest first.
  std::vector<std::tuple<double, int, int>> pairs;
  const double cosMax = std::cos(params.max_angle_deg * kDeg);
  for (std::size_t j = 0; j < after.size(); ++j) {
    const EdgeLine& b = after[j];
    const Eigen::Vector3d db = (b.p1 - b.p0).normalized();
    const Eigen::Vector3d mid = 0.5 * (b.p0 + b.p1);
    const Plane* b0 = planeById(after_planes, b.planes[0]);
    const Plane* b1 = planeById(after_planes, b.planes[1]);
    if (!b0 || !b1) continue;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const EdgeLine& a = before[i];
      const Eigen::Vector3d da = (a.p1 - a.p0).normalized();
      if (std::abs(da.dot(db)) < cosMax) continue;
      // Distance of b's midpoint from a's line, and overlap of the two segments along a.
      const Eigen::Vector3d rel = mid - a.p0;
      const double distance = (rel - rel.dot(da) * da).norm();
      if (distance > params.max_distance) continue;
      const double s0 = (b.p0 - a.p0).dot(da), s1 = (b.p1 - a.p0).dot(da);
      const double overlap = std::min(std::max(s0, s1), a.length()) - std::max(std::min(s0, s1), 0.0);
      if (overlap <= 0) continue;
      const Plane* a0 = planeById(before_planes, a.planes[0]);
      const Plane* a1 = planeById(before_planes, a.planes[1]);
      if (!a0 || !a1) continue;
      const bool straight = samePlane(*a0, *b0, mid, params) && samePlane(*a1, *b1, mid, params);
      const bool crossed = samePlane(*a0, *b1, mid, params) && samePlane(*a1, *b0, mid, params);
      if (!straight && !crossed) continue;
      pairs.emplace_back(distance, static_cast<int>(i), static_cast<int>(j));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> match(after.size(), -1);
  std::vector<char> taken(before.size(), 0);
  for (const auto& [distance, i, j] : pairs) {
    if (taken[i] || match[j] >= 0) continue;
    taken[i] = 1;
    match[j] = i;
  }
  return match;
}

void carryLineUids(const std::vector<EdgeLine>& before, const std::vector<Plane>& before_planes,
                   std::vector<EdgeLine>& after, const std::vector<Plane>& after_planes, const LineMatchParams& params,
                   int& next_uid) {
  const std::vector<int> match = matchLines(before, before_planes, after, after_planes, params);
  for (std::size_t j = 0; j < after.size(); ++j)
    after[j].uid = match[j] >= 0 && before[match[j]].uid >= 0 ? before[match[j]].uid : next_uid++;
}

}  // namespace seamline::edges
