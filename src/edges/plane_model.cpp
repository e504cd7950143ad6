#include "edges/plane_model.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace seamline::edges {

PlaneFit fitPlane(const Moments& m, const Eigen::Vector3d& reference, bool fast) {
  PlaneFit f;
  if (m.n < 3) return f;
  const Eigen::Vector3d mean = m.sum / m.n;
  const Eigen::Matrix3d cov = m.outer / m.n - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  if (fast)
    es.computeDirect(cov);
  else
    es.compute(cov);
  if (es.info() != Eigen::Success) return f;
  // Eigenvalues ascend: the first eigenvector is the plane normal.
  f.plane.normal = es.eigenvectors().col(0).normalized();
  f.centroid = reference + mean;
  f.plane.d = -f.plane.normal.dot(f.centroid);
  f.rms = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  const double sum = es.eigenvalues().sum();
  f.variation = sum > 0 ? std::max(0.0, es.eigenvalues()(0)) / sum : 1.0;
  f.ok = es.eigenvalues()(1) > 0;
  return f;
}

bool planeThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, PlaneModel& out) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d n = ab.cross(ac);
  const double len = n.norm();
  // Reject slivers: the triangle's area must be a fair part of its edge lengths squared.
  if (len < 1e-12 || len < 0.05 * ab.norm() * ac.norm()) return false;
  out.normal = n / len;
  out.d = -out.normal.dot(a);
  return true;
}

void unitBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  e1 = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
  e2 = n.cross(e1);
}

}  // namespace seamline::edges
