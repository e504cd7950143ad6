#include "edges/corners.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>

namespace seamline::edges {

double distanceToSegment(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

void snapLinesToCorners(std::vector<EdgeLine>& lines, const std::vector<Corner>& corners, double snap) {
  for (const Corner& c : corners)
    for (EdgeLine& l : lines) {
      const int a = l.planes[0], b = l.planes[1];
      auto in = [&](int id) { return c.planes[0] == id || c.planes[1] == id || c.planes[2] == id; };
      if (!in(a) || !in(b)) continue;
      if ((l.p0 - c.point).norm() <= snap) l.p0 = c.point;
      if ((l.p1 - c.point).norm() <= snap) l.p1 = c.point;
    }
}

std::vector<Corner> findCorners(const std::vector<Plane>& planes, const std::vector<EdgeLine>& lines,
                                const CornerParams& params) {
  std::vector<Corner> corners;
  if (!params.enabled) return corners;
  std::map<std::pair<int, int>, std::vector<const EdgeLine*>> byPair;
  for (const auto& l : lines)
    byPair[{std::min(l.planes[0], l.planes[1]), std::max(l.planes[0], l.planes[1])}].push_back(&l);
  std::map<int, const Plane*> byId;
  for (const auto& p : planes) byId[p.id] = &p;
  const double sinMin = std::sin(params.min_angle_deg * M_PI / 180.0);

  auto near = [&](int i, int j, const Eigen::Vector3d& q) {
    const auto it = byPair.find({std::min(i, j), std::max(i, j)});
    if (it == byPair.end()) return false;
    for (const EdgeLine* l : it->second)
      if (distanceToSegment(q, l->p0, l->p1) <= params.max_distance) return true;
    return false;
  };

  std::vector<int> ids;
  for (const auto& p : planes) ids.push_back(p.id);
  for (std::size_t a = 0; a < ids.size(); ++a)
    for (std::size_t b = a + 1; b < ids.size(); ++b) {
      if (!byPair.count({std::min(ids[a], ids[b]), std::max(ids[a], ids[b])})) continue;
      for (std::size_t c = b + 1; c < ids.size(); ++c) {
        const PlaneModel& A = byId[ids[a]]->model;
        const PlaneModel& B = byId[ids[b]]->model;
        const PlaneModel& C = byId[ids[c]]->model;
        if (A.normal.cross(B.normal).norm() < sinMin || B.normal.cross(C.normal).norm() < sinMin ||
            A.normal.cross(C.normal).norm() < sinMin)
          continue;
        Eigen::Matrix3d N;
        N.row(0) = A.normal.transpose();
        N.row(1) = B.normal.transpose();
        N.row(2) = C.normal.transpose();
        if (std::abs(N.determinant()) < 0.1 * sinMin) continue;
        const Eigen::Vector3d q = N.colPivHouseholderQr().solve(Eigen::Vector3d(-A.d, -B.d, -C.d));
        if (near(ids[a], ids[b], q) && near(ids[b], ids[c], q) && near(ids[a], ids[c], q))
          corners.push_back(Corner{q, {ids[a], ids[b], ids[c]}});
      }
    }
  return corners;
}

}  // namespace seamline::edges
