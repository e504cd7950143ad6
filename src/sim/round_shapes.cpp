#include "sim/round_shapes.h"

#include <cmath>
#include <limits>

namespace seamline::sim {

namespace {

// Both roots of |o + t d - c|^2 = r^2 (a sphere); false when the ray misses it.
bool sphereRoots(const Eigen::Vector3d& c, double r, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t0,
                 double& t1) {
  const Eigen::Vector3d oc = o - c;
  const double A = d.squaredNorm(), B = 2 * d.dot(oc), C = oc.squaredNorm() - r * r;
  const double disc = B * B - 4 * A * C;
  if (disc < 0 || A < 1e-18) return false;
  const double s = std::sqrt(disc);
  t0 = (-B - s) / (2 * A);
  t1 = (-B + s) / (2 * A);
  return true;
}

// The entry of the ray into the convex solid, and its exit; false on a miss.
bool convexInterval(const ConvexSolid& solid, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                    double& t_enter, double& t_exit, Eigen::Vector3d& n_enter) {
  t_enter = -std::numeric_limits<double>::infinity();
  t_exit = std::numeric_limits<double>::infinity();
  for (const auto& f : solid.faces) {
    const double denom = f.normal.dot(dir);
    const double num = f.offset - f.normal.dot(origin);
    if (std::abs(denom) < 1e-15) {
      if (num < 0) return false;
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
  return t_enter <= t_exit;
}

}  // namespace

bool insideInterval(const RoundCut& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double& t0,
                    double& t1) {
  const Eigen::Vector3d oc = origin - c.point;
  const Eigen::Vector3d dp = dir - dir.dot(c.axis) * c.axis, op = oc - oc.dot(c.axis) * c.axis;
  const double A = dp.squaredNorm(), B = 2 * dp.dot(op), C = op.squaredNorm() - c.radius * c.radius;
  if (A < 1e-18) {
    // Along the axis: inside everywhere or nowhere.
    if (C > 0) return false;
    t0 = -std::numeric_limits<double>::infinity();
    t1 = std::numeric_limits<double>::infinity();
    return true;
  }
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  t0 = (-B - s) / (2 * A);
  t1 = (-B + s) / (2 * A);
  return true;
}

bool intersect(const Capsule& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min, RayHit& hit) {
  bool any = false;
  auto take = [&](double t, const Eigen::Vector3d& n) {
    if (t < t_min || (any && t >= hit.t)) return;
    hit.t = t;
    hit.normal = n;
    any = true;
  };
  const Eigen::Vector3d ab = c.b - c.a;
  const double len = ab.norm();
  const Eigen::Vector3d axis = ab / len;
  // The round side, between the end caps' planes.
  double t0 = 0, t1 = 0;
  if (insideInterval(RoundCut{c.a, axis, c.radius}, origin, dir, t0, t1) && std::isfinite(t0)) {
    const Eigen::Vector3d p = origin + t0 * dir - c.a;
    const double h = p.dot(axis);
    if (h >= 0 && h <= len) take(t0, (p - h * axis).normalized());
  }
  // The hemispherical ends: the part of each sphere beyond its cap plane.
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d& centre = end ? c.b : c.a;
    if (!sphereRoots(centre, c.radius, origin, dir, t0, t1)) continue;
    const Eigen::Vector3d q = origin + t0 * dir - centre;
    const double h = q.dot(axis);
    if ((end == 0 && h <= 0) || (end == 1 && h >= 0)) take(t0, q.normalized());
  }
  return any;
}

bool intersect(const CarvedSolid& s, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
               RayHit& hit) {
  double tin = 0, tout = 0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (!convexInterval(s.solid, origin, dir, tin, tout, n)) return false;
  tin = std::max(tin, t_min);
  // Walk from the entry: inside a cut, jump to where the ray leaves it (there
  // the surface is the cut's, facing its axis), until a point of the solid is left.
  bool moved = true;
  for (int guard = 0; moved && guard < 8; ++guard) {
    moved = false;
    for (const RoundCut& c : s.cuts) {
      double c0 = 0, c1 = 0;
      if (!insideInterval(c, origin, dir, c0, c1) || !(c0 < tin && tin < c1)) continue;
      tin = c1;
      const Eigen::Vector3d q = origin + tin * dir - c.point;
      n = -(q - q.dot(c.axis) * c.axis).normalized();
      moved = true;
    }
  }
  if (!std::isfinite(tin) || tin > tout) return false;
  hit.t = tin;
  hit.normal = n;
  return true;
}

}  // namespace seamline::sim
