#pragma once
// Mock-up parts as convex solids (intersections of half-spaces), so a ray hit is exact.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/types.h"

namespace seamline::sim {

struct HalfSpace {
  Eigen::Vector3d normal;  // unit, pointing out of the solid
  double offset = 0;       // inside when normal . x <= offset
};

struct ConvexSolid {
  std::string name;
  std::vector<HalfSpace> faces;
  Rgb albedo{90, 90, 95};
};

// A solid round bar (a steel tube's outside): axis from `base` along unit
// `axis` for `length`, radius `radius`, with flat end caps.
struct Cylinder {
  std::string name;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double length = 0.2, radius = 0.05;
  Rgb albedo{90, 90, 95};
};

struct RayHit {
  double t = 0;  // along the ray direction (not normalised)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  int solid = -1;
};

// A box from its centre, half sizes along its own axes, and the axes as columns.
ConvexSolid makeBox(const std::string& name, const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                    const Eigen::Matrix3d& axes = Eigen::Matrix3d::Identity());
// An axis-aligned box from its min and max corners.
ConvexSolid makeAlignedBox(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// Nearest hit with t > t_min of the ray origin + t dir; false when it misses.
bool intersect(const ConvexSolid& solid, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
               RayHit& hit);
bool intersect(const Cylinder& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min, RayHit& hit);
bool intersectAll(const std::vector<ConvexSolid>& solids, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                  RayHit& hit);
// Solids first (hit.solid = index), then cylinders (hit.solid = solids.size() + index).
bool intersectAll(const std::vector<ConvexSolid>& solids, const std::vector<Cylinder>& cylinders,
                  const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, RayHit& hit);

}  // namespace seamline::sim
