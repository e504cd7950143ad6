#pragma once
// Non-convex pieces of real parts, kept exact for ray casting: a capsule (a weld
// bead or a tack: a round bar with hemispherical ends) and a convex solid with
// round bars cut out of it (the concave root radius of a rolled section).
#include <Eigen/Core>

#include <string>
#include <vector>

#include "sim/convex_solid.h"

namespace seamline::sim {

// The points within `radius` of the segment a-b.
struct Capsule {
  std::string name;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::UnitX();
  double radius = 0.005;
  Rgb albedo{90, 90, 95};
};

// An infinitely long round bar, to be cut out of a solid.
struct RoundCut {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit
  double radius = 0.01;
};

// `solid` minus every one of `cuts`: a fillet of weld metal or of a rolled
// section's root radius is a prism in the corner minus the bar that rounds it.
struct CarvedSolid {
  ConvexSolid solid;
  std::vector<RoundCut> cuts;
};

// Nearest hit with t > t_min of origin + t dir (the ray starts outside); false on a miss.
bool intersect(const Capsule& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min, RayHit& hit);
bool intersect(const CarvedSolid& s, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
               RayHit& hit);

// Where the ray is inside the infinite bar: [t0, t1]; false when it never is.
bool insideInterval(const RoundCut& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double& t0,
                    double& t1);

}  // namespace seamline::sim
