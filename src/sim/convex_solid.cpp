#include "sim/convex_solid.h"

#include <limits>

namespace seamline::sim {

ConvexSolid makeBox(const std::string& name, const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                    const Eigen::Matrix3d& axes) {
  ConvexSolid s;
  s.name = name;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d n = axes.col(a).normalized();
    s.faces.push_back({n, n.dot(center) + half[a]});
    s.faces.push_back({-n, -n.dot(center) + half[a]});
  }
  return s;
}

ConvexSolid makeAlignedBox(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return makeBox(name, 0.5 * (lo + hi), 0.5 * (hi - lo));
}

// Cyrus-Beck clipping of the ray against every face.
bool intersect(const ConvexSolid& solid, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
               RayHit& hit) {
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n_enter = Eigen::Vector3d::Zero();
  for (const auto& f : solid.faces) {
    const double denom = f.normal.dot(dir);
    const double num = f.offset - f.normal.dot(origin);
    if (std::abs(denom) < 1e-15) {
      if (num < 0) return false;  // parallel and outside
      continue;
    }
    const double t = num / denom;
    if (denom < 0) {
      if (t > t_enter) {
        t_enter = t;
        n_enter = f.normal;
      }
    } else if (t < t_exit) {
      t_exit = t;
    }
    if (t_enter > t_exit) return false;
  }
  if (t_enter < t_min || t_enter > t_exit) return false;
  hit.t = t_enter;
  hit.normal = n_enter;
  return true;
}

bool intersectAll(const std::vector<ConvexSolid>& solids, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                  RayHit& hit) {
  bool any = false;
  RayHit h;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (intersect(solids[i], origin, dir, 1e-9, h) && (!any || h.t < hit.t)) {
      hit = h;
      hit.solid = static_cast<int>(i);
      any = true;
    }
  }
  return any;
}

bool intersect(const Cylinder& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
               RayHit& hit) {
  bool any = false;
  // The side: |(o + t d - base) x axis| = radius.
  const Eigen::Vector3d oc = origin - c.base;
  const Eigen::Vector3d dp = dir - dir.dot(c.axis) * c.axis, op = oc - oc.dot(c.axis) * c.axis;
  const double A = dp.squaredNorm(), B = 2 * dp.dot(op), C = op.squaredNorm() - c.radius * c.radius;
  const double disc = B * B - 4 * A * C;
  if (A > 1e-18 && disc >= 0) {
    for (double sgn : {-1.0, 1.0}) {
      const double t = (-B + sgn * std::sqrt(disc)) / (2 * A);
      if (t < t_min || (any && t >= hit.t)) continue;
      const Eigen::Vector3d p = origin + t * dir - c.base;
      const double h = p.dot(c.axis);
      if (h < 0 || h > c.length) continue;
      hit.t = t;
      hit.normal = (p - h * c.axis).normalized();
      any = true;
    }
  }
  // The end caps.
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d n = end ? c.axis : Eigen::Vector3d(-c.axis);
    const Eigen::Vector3d centre = c.base + (end ? c.length : 0.0) * c.axis;
    const double denom = n.dot(dir);
    if (std::abs(denom) < 1e-15) continue;
    const double t = n.dot(centre - origin) / denom;
    if (t < t_min || (any && t >= hit.t)) continue;
    const Eigen::Vector3d p = origin + t * dir - centre;
    if (p.squaredNorm() > c.radius * c.radius) continue;
    hit.t = t;
    hit.normal = n;
    any = true;
  }
  return any;
}

bool intersectAll(const std::vector<ConvexSolid>& solids, const std::vector<Cylinder>& cylinders,
                  const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, RayHit& hit) {
  bool any = intersectAll(solids, origin, dir, hit);
  RayHit h;
  for (std::size_t i = 0; i < cylinders.size(); ++i)
    if (intersect(cylinders[i], origin, dir, 1e-9, h) && (!any || h.t < hit.t)) {
      hit = h;
      hit.solid = static_cast<int>(solids.size() + i);
      any = true;
    }
  return any;
}

}  // namespace seamline::sim
