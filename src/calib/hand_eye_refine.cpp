// The joint refinement of P and Q over every pose (Levenberg-Marquardt, Eigen).
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

#include "calib/hand_eye_solvers.h"
#include "calib/pose_math.h"

namespace seamline::calib::detail {

PoseEquations equationsOf(const std::vector<PosePair>& pairs, HandEyeSetup setup) {
  PoseEquations eq;
  for (const auto& p : pairs) {
    eq.G.push_back(setup == HandEyeSetup::EyeInHand ? Eigen::Isometry3d(p.flange.inverse()) : p.flange);
    eq.C.push_back(p.target);
  }
  return eq;
}

Eigen::Isometry3d targetFor(const PoseEquations& eq, const Eigen::Isometry3d& P) {
  std::vector<Eigen::Isometry3d> q;
  for (std::size_t i = 0; i < eq.G.size(); ++i) q.push_back(eq.G[i].inverse() * P * eq.C[i]);
  return meanPose(q);
}

Residual residualOf(const Eigen::Isometry3d& G, const Eigen::Isometry3d& C, const Eigen::Isometry3d& P,
                    const Eigen::Isometry3d& Q) {
  const Eigen::Isometry3d predicted = P.inverse() * G * Q;
  Residual r;
  r.rotation = rotationLog(predicted.linear() * C.linear().transpose());
  r.translation = predicted.translation() - C.translation();
  return r;
}

void rmsOf(const PoseEquations& eq, const Eigen::Isometry3d& P, const Eigen::Isometry3d& Q, double& rms_rotation,
           double& rms_translation) {
  double r2 = 0, t2 = 0;
  for (std::size_t i = 0; i < eq.G.size(); ++i) {
    const Residual r = residualOf(eq.G[i], eq.C[i], P, Q);
    r2 += r.rotation.squaredNorm();
    t2 += r.translation.squaredNorm();
  }
  const double n = std::max<std::size_t>(1, eq.G.size());
  rms_rotation = std::sqrt(r2 / n);
  rms_translation = std::sqrt(t2 / n);
}

namespace {

// The 12 parameters: P's and Q's rotation vector and translation, applied as
// R <- R exp(w), t <- t + v around the current estimate.
struct Estimate {
  Eigen::Isometry3d P, Q;
  Estimate moved(const Eigen::Matrix<double, 12, 1>& d) const {
    Estimate e = *this;
    e.P.linear() = P.linear() * rotationExp(d.segment<3>(0));
    e.P.translation() = P.translation() + d.segment<3>(3);
    e.Q.linear() = Q.linear() * rotationExp(d.segment<3>(6));
    e.Q.translation() = Q.translation() + d.segment<3>(9);
    return e;
  }
};

Eigen::VectorXd weightedResiduals(const PoseEquations& eq, const Estimate& e, double sigma_r, double sigma_t) {
  Eigen::VectorXd r(6 * eq.G.size());
  for (std::size_t i = 0; i < eq.G.size(); ++i) {
    const Residual ri = residualOf(eq.G[i], eq.C[i], e.P, e.Q);
    r.segment<3>(6 * i) = ri.rotation / sigma_r;
    r.segment<3>(6 * i + 3) = ri.translation / sigma_t;
  }
  return r;
}

// One Levenberg-Marquardt run at fixed weights; returns the iterations used.
int minimise(const PoseEquations& eq, Estimate& e, double sigma_r, double sigma_t, int max_iterations) {
  double lambda = 1e-3;
  Eigen::VectorXd r = weightedResiduals(eq, e, sigma_r, sigma_t);
  double cost = r.squaredNorm();
  int it = 0;
  for (; it < max_iterations; ++it) {
    // Central differences: 12 parameters, so 24 evaluations of cheap residuals.
    Eigen::MatrixXd J(r.size(), 12);
    for (int k = 0; k < 12; ++k) {
      Eigen::Matrix<double, 12, 1> d = Eigen::Matrix<double, 12, 1>::Zero();
      const double h = 1e-7;  // rad or m: far below any noise, far above rounding
      d(k) = h;
      J.col(k) =
          (weightedResiduals(eq, e.moved(d), sigma_r, sigma_t) - weightedResiduals(eq, e.moved(-d), sigma_r, sigma_t)) /
          (2 * h);
    }
    const Eigen::Matrix<double, 12, 12> H = J.transpose() * J;
    const Eigen::Matrix<double, 12, 1> g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::Matrix<double, 12, 12> A = H;
      A.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
      const Eigen::Matrix<double, 12, 1> step = -A.ldlt().solve(g);
      if (!step.allFinite()) break;
      const Estimate next = e.moved(step);
      const Eigen::VectorXd rn = weightedResiduals(eq, next, sigma_r, sigma_t);
      const double nc = rn.squaredNorm();
      if (nc < cost) {
        const double gain = cost - nc;
        e = next;
        r = rn;
        cost = nc;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (gain < 1e-12 * (1 + cost) || step.norm() < 1e-12) return it + 1;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return it;
}

}  // namespace

Refinement refine(const PoseEquations& eq, const Eigen::Isometry3d& P0, const Eigen::Isometry3d& Q0,
                  int max_iterations) {
  Estimate e{P0, Q0};
  Refinement out;
  // The two kinds of residual are weighted by their own spread, re-estimated
  // from the solution: rotation and translation noise of a target pose differ
  // by camera, board and distance. Floors keep exact data finite.
  for (int round = 0; round < 3; ++round) {
    double sr = 0, st = 0;
    rmsOf(eq, e.P, e.Q, sr, st);
    sr = std::max(sr / std::sqrt(3.0), 1e-9);
    st = std::max(st / std::sqrt(3.0), 1e-9);
    out.iterations += minimise(eq, e, sr, st, max_iterations);
  }
  out.P = orthonormalised(e.P);
  out.Q = orthonormalised(e.Q);
  return out;
}

}  // namespace seamline::calib::detail
