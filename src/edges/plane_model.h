#pragma once
// Least-squares planes from accumulated first and second moments, so a plane can
// be refit from voxel summaries exactly as from all of their points.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace seamline::edges {

// Sums of points relative to a reference point (kept small for precision).
struct Moments {
  double n = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();

  void add(const Eigen::Vector3d& p_rel) {
    n += 1;
    sum += p_rel;
    outer += p_rel * p_rel.transpose();
  }
  void add(const Moments& m) {
    n += m.n;
    sum += m.sum;
    outer += m.outer;
  }
};

// n . x + d = 0 with |n| = 1.
struct PlaneModel {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0;

  double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
  void flip() {
    normal = -normal;
    d = -d;
  }
};

struct PlaneFit {
  PlaneModel plane;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double rms = 0;        // root mean square distance of the points to the plane
  double variation = 1;  // lambda_min / (sum of eigenvalues): 0 flat, 1/3 isotropic
  bool ok = false;
};

// The smallest eigenvalue of a symmetric 3x3 matrix and a unit eigenvector of
// it, in closed form: the local normals need nothing else, and a full solver
// computes all three pairs (it was a fifth of the voxel grid's time). Accurate
// to rounding when lambda0 stands apart from lambda1, as on any flat patch.
struct SmallestEigen {
  double lambda0 = 0, lambda1 = 0;  // the smallest eigenvalue and the next
  double trace = 0;                 // the sum of all three
  Eigen::Vector3d vector = Eigen::Vector3d::UnitZ();
  bool ok = false;  // false for a multiple of the identity or lambda1 <= 0
};
SmallestEigen smallestEigen(const Eigen::Matrix3d& a);

// PCA of the moments; `reference` is the point the moments are relative to.
// `fast` uses smallestEigen: good for local normals, less exact.
PlaneFit fitPlane(const Moments& m, const Eigen::Vector3d& reference, bool fast = false);

// Plane through three points; ok is false for (nearly) collinear points.
// Two unit vectors across the unit vector n (n, e1, e2 right-handed).
void unitBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2);

bool planeThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, PlaneModel& out);

}  // namespace seamline::edges
