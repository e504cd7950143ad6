#include "seam/smoothing_spline.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace seamline::seam {

namespace {

// Uniform cubic B-spline: the 4 basis values (and derivatives) at local u in [0, 1).
void basis(double u, double b[4]) {
  const double v = 1 - u;
  b[0] = v * v * v / 6;
  b[1] = (3 * u * u * u - 6 * u * u + 4) / 6;
  b[2] = (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6;
  b[3] = u * u * u / 6;
}
void basisDerivative(double u, double b[4]) {
  b[0] = -(1 - u) * (1 - u) / 2;
  b[1] = (3 * u * u - 4 * u) / 2;
  b[2] = (-3 * u * u + 2 * u + 1) / 2;
  b[3] = u * u / 2;
}

// The segment index and local coordinate of t.
void locate(const SmoothingSpline& s, double t, int& seg, double& u) {
  const int segments = static_cast<int>(s.control.size()) - 3;
  const double x = (std::clamp(t, s.t0, s.t1) - s.t0) / s.knot_step;
  seg = std::min(segments - 1, std::max(0, static_cast<int>(std::floor(x))));
  u = x - seg;
}

}  // namespace

Eigen::Vector3d SmoothingSpline::position(double t) const {
  int seg;
  double u, b[4];
  locate(*this, t, seg, u);
  basis(u, b);
  return b[0] * control[seg] + b[1] * control[seg + 1] + b[2] * control[seg + 2] + b[3] * control[seg + 3];
}

Eigen::Vector3d SmoothingSpline::derivative(double t) const {
  int seg;
  double u, b[4];
  locate(*this, t, seg, u);
  basisDerivative(u, b);
  return (b[0] * control[seg] + b[1] * control[seg + 1] + b[2] * control[seg + 2] + b[3] * control[seg + 3]) /
         knot_step;
}

SmoothingSpline fitSmoothingSpline(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& pts,
                                   double knot_spacing, double smoothing) {
  if (pts.size() < 8 || t.size() != pts.size())
    throw Error("too few points for the spline: " + std::to_string(pts.size()) + " (at least 8)");
  SmoothingSpline s;
  s.t0 = t.front();
  s.t1 = t.back();
  if (!(s.t1 - s.t0 > 1e-6)) throw Error("the marked points do not extend along a path");
  const int segments = std::max(1, static_cast<int>(std::ceil((s.t1 - s.t0) / knot_spacing)));
  s.knot_step = (s.t1 - s.t0) / segments;
  const int K = segments + 3;
  s.control.assign(K, Eigen::Vector3d::Zero());
  // Normal equations B^T B and B^T P (B is banded: 4 non-zeros a row).
  Eigen::MatrixXd BtB = Eigen::MatrixXd::Zero(K, K);
  Eigen::MatrixXd BtP = Eigen::MatrixXd::Zero(K, 3);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    int seg;
    double u, b[4];
    locate(s, t[i], seg, u);
    basis(u, b);
    for (int a = 0; a < 4; ++a) {
      BtP.row(seg + a) += b[a] * pts[i].transpose();
      for (int c = 0; c < 4; ++c) BtB(seg + a, seg + c) += b[a] * b[c];
    }
  }
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(K - 2, K);
  for (int r = 0; r < K - 2; ++r) {
    D(r, r) = 1;
    D(r, r + 1) = -2;
    D(r, r + 2) = 1;
  }
  const Eigen::MatrixXd DtD = D.transpose() * D;
  double yy = 0;
  for (const auto& p : pts) yy += p.squaredNorm();
  const double n = static_cast<double>(pts.size());

  auto solve = [&](double lambda, Eigen::MatrixXd& C, double& rss, double& edf) {
    const Eigen::MatrixXd A = BtB + lambda * DtD;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    C = ldlt.solve(BtP);
    // rss = |P|^2 - 2 tr(C^T B^T P) + tr(C^T B^T B C); edf = tr(A^-1 B^T B).
    rss = std::max(0.0, yy - 2 * (C.transpose() * BtP).trace() + (C.transpose() * BtB * C).trace());
    edf = ldlt.solve(BtB).trace();
  };
  Eigen::MatrixXd C;
  double rss = 0, edf = 0;
  double lambda = smoothing;
  if (smoothing <= 0) {
    // Generalised cross-validation over a log grid: the smoothing the data's own noise asks for.
    double bestScore = std::numeric_limits<double>::infinity();
    const double scale = BtB.trace() / K;
    for (double e = -6; e <= 4; e += 0.5) {
      const double l = scale * std::pow(10.0, e);
      solve(l, C, rss, edf);
      const double denom = 1 - edf / n;
      const double gcv = rss / (n * denom * denom);
      if (denom > 0 && gcv < bestScore) {
        bestScore = gcv;
        lambda = l;
      }
    }
    s.chosen_by_gcv = true;
  }
  solve(lambda, C, rss, edf);
  for (int k = 0; k < K; ++k) s.control[k] = C.row(k).transpose();
  s.smoothing = lambda;
  s.residual_rms = std::sqrt(rss / n);
  return s;
}

}  // namespace seamline::seam
