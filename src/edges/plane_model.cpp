#include "edges/plane_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace seamline::edges {

namespace {

// lambda0 by Newton's method on det(A - l I) = -l^3 + t l^2 - c l + d from
// l = 0, below every eigenvalue of a covariance: the cubic falls and is convex
// there, so the steps climb to lambda0 without overshooting. On a flat patch
// (lambda0 a tenth of lambda1 or less) four or five steps reach rounding; false
// when eight do not (lambda0 close to lambda1: an edge or a blob).
bool newtonSmallest(const Eigen::Matrix3d& a, double t, double& lambda0, double& lambda1) {
  const double c = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1) + a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2) + a(1, 1) * a(2, 2) -
                   a(1, 2) * a(1, 2);
  const double d = a.determinant();
  double l = 0;
  for (int i = 0; i < 8; ++i) {
    const double f = ((t - l) * l - c) * l + d;
    const double slope = (2 * t - 3 * l) * l - c;
    if (!(slope < 0)) return false;
    const double step = f / slope;
    l -= step;
    if (std::abs(step) <= 1e-15 * t) {
      // The other two roots solve l^2 - s l + (c - l0 s) = 0 with s = t - l0.
      const double s = t - l, prod = c - l * s;
      lambda0 = l;
      lambda1 = (s - std::sqrt(std::max(0.0, s * s - 4 * prod))) / 2;
      return true;
    }
  }
  return false;
}

// lambda0 and lambda1 by the trigonometric solution of the cubic (Smith 1961),
// for B = (A - q I) / p whose eigenvalues are 2 cos(phi + 2 pi k / 3).
bool trigonometricSmallest(const Eigen::Matrix3d& a, double t, double& lambda0, double& lambda1) {
  const double q = t / 3;
  const double off = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  const double diag = (a(0, 0) - q) * (a(0, 0) - q) + (a(1, 1) - q) * (a(1, 1) - q) + (a(2, 2) - q) * (a(2, 2) - q);
  const double p = std::sqrt((diag + 2 * off) / 6);
  if (!(p > 0)) return false;  // a multiple of the identity (or NaN): no direction stands out
  const Eigen::Matrix3d b = (a - q * Eigen::Matrix3d::Identity()) / p;
  const double phi = std::acos(std::clamp(b.determinant() / 2, -1.0, 1.0)) / 3;
  constexpr double kThird = 2.0943951023931954923;  // 2 pi / 3
  lambda0 = q + 2 * p * std::cos(phi + kThird);
  lambda1 = 3 * q - lambda0 - (q + 2 * p * std::cos(phi));
  return true;
}

}  // namespace

SmallestEigen smallestEigen(const Eigen::Matrix3d& a) {
  SmallestEigen out;
  out.trace = a.trace();
  if (!newtonSmallest(a, out.trace, out.lambda0, out.lambda1) &&
      !trigonometricSmallest(a, out.trace, out.lambda0, out.lambda1))
    return out;
  // The eigenvector is across the rows of A - lambda0 I: the longest cross
  // product of two of them is the best conditioned of the three.
  const Eigen::Matrix3d r = a - out.lambda0 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d c[3] = {r.row(0).cross(r.row(1)), r.row(0).cross(r.row(2)), r.row(1).cross(r.row(2))};
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (c[i].squaredNorm() > c[best].squaredNorm()) best = i;
  const double len = c[best].norm();
  // lambda1 > 0 as the full solver's callers asked: a line of points (a double
  // smallest root) may still pass by rounding, with a vector of chance, as it
  // did with the full solver; the flatness tests that follow are the filter.
  if (!(len > 0) || !(out.lambda1 > 0)) return out;
  out.vector = c[best] / len;
  out.ok = true;
  return out;
}

PlaneFit fitPlane(const Moments& m, const Eigen::Vector3d& reference, bool fast) {
  PlaneFit f;
  if (m.n < 3) return f;
  const Eigen::Vector3d mean = m.sum / m.n;
  const Eigen::Matrix3d cov = m.outer / m.n - mean * mean.transpose();
  Eigen::Vector3d normal;
  double lambda0 = 0, lambda1 = 0, sum = 0;
  if (fast) {
    const SmallestEigen e = smallestEigen(cov);
    if (!e.ok) return f;
    normal = e.vector, lambda0 = e.lambda0, lambda1 = e.lambda1, sum = e.trace;
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    if (es.info() != Eigen::Success) return f;
    // Eigenvalues ascend: the first eigenvector is the plane normal.
    normal = es.eigenvectors().col(0).normalized();
    lambda0 = es.eigenvalues()(0), lambda1 = es.eigenvalues()(1), sum = es.eigenvalues().sum();
  }
  f.plane.normal = normal;
  f.centroid = reference + mean;
  f.plane.d = -f.plane.normal.dot(f.centroid);
  f.rms = std::sqrt(std::max(0.0, lambda0));
  f.variation = sum > 0 ? std::max(0.0, lambda0) / sum : 1.0;
  f.ok = lambda1 > 0;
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
