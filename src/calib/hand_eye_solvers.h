#pragma once
// The solvers behind calibrateHandEye (hand_eye.h), in the form C_i = P^-1 G_i Q.
// Eigen in, Eigen out: OpenCV stays inside hand_eye_closed_forms.cpp.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "calib/hand_eye.h"

namespace seamline::calib::detail {

// The equation's data: G_i (from the flange poses and the setup) and C_i.
struct PoseEquations {
  std::vector<Eigen::Isometry3d> G, C;
};
PoseEquations equationsOf(const std::vector<PosePair>& pairs, HandEyeSetup setup);

// One of OpenCV's five AX = XB closed forms: P, or false when it failed (threw,
// or returned something that is no rotation).
bool closedForm(HandEyeMethod method, const PoseEquations& eq, Eigen::Isometry3d& P);
// OpenCV's robot-world forms (0: Shah 2013, 1: Li 2010): P and Q together.
bool robotWorld(int which, const PoseEquations& eq, Eigen::Isometry3d& P, Eigen::Isometry3d& Q);

// Q for a given P: the mean of G_i^-1 P C_i.
Eigen::Isometry3d targetFor(const PoseEquations& eq, const Eigen::Isometry3d& P);

// Per pose: the rotation (rad) and translation (m) of the predicted C_i against the measured one.
struct Residual {
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     // rotation vector of R_pred R_meas^T
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // t_pred - t_meas, camera frame
};
Residual residualOf(const Eigen::Isometry3d& G, const Eigen::Isometry3d& C, const Eigen::Isometry3d& P,
                    const Eigen::Isometry3d& Q);
// Root mean square of the rotation angles (rad) and translation lengths (m).
void rmsOf(const PoseEquations& eq, const Eigen::Isometry3d& P, const Eigen::Isometry3d& Q, double& rms_rotation,
           double& rms_translation);

// Every pose's residual together: Levenberg-Marquardt over P and Q, each kind
// weighted by the spread of its residuals (re-estimated a few times).
struct Refinement {
  Eigen::Isometry3d P = Eigen::Isometry3d::Identity(), Q = Eigen::Isometry3d::Identity();
  int iterations = 0;
};
Refinement refine(const PoseEquations& eq, const Eigen::Isometry3d& P0, const Eigen::Isometry3d& Q0,
                  int max_iterations);

}  // namespace seamline::calib::detail
