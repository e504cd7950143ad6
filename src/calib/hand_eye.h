#pragma once
// Hand-eye calibration: where a camera sits on the robot's flange (eye-in-hand),
// or where a fixed camera sits in the robot base (eye-to-hand), from pose pairs:
// the flange's pose in the base (the robot's reading) and a calibration target's
// pose in the camera (a chessboard's, from its image).
//
// Both setups are one equation per pose i, C_i = P^-1 G_i Q, with C_i the
// target in the camera and
//   eye-in-hand: G_i = F_i^-1, P = the camera in the flange, Q = the target in the base;
//   eye-to-hand: G_i = F_i,    P = the camera in the base,   Q = the target in the flange.
// The closed forms (Tsai, Park, Horaud, Andreff, Daniilidis) solve the motions
// between poses (AX = XB) with OpenCV's calibrateHandEye; `Refined` starts from
// the best of them (and of OpenCV's robot-world forms, Shah and Li) and
// minimises every pose's residual together over P and Q (Levenberg-Marquardt),
// each residual weighted by the spread of its kind (rotation, translation).
//
// Plain structs in and out, a Progress* for cancel: the CLI and (later) a
// workbench job call the same function.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "core/progress.h"

namespace seamline::calib {

enum class HandEyeMethod { Tsai, Park, Horaud, Andreff, Daniilidis, Refined };
enum class HandEyeSetup { EyeInHand, EyeToHand };

// "tsai", ..., "refined"; "eye_in_hand", "eye_to_hand".
const char* methodName(HandEyeMethod m);
const std::vector<std::string>& methodNames();
HandEyeMethod parseMethod(const std::string& name);  // throws Error for an unknown name
const char* setupName(HandEyeSetup s);

struct PosePair {
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();  // the flange in the robot base, m
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // the target in the camera, m
};

struct HandEyeOptions {
  HandEyeMethod method = HandEyeMethod::Refined;
  HandEyeSetup setup = HandEyeSetup::EyeInHand;
  // A pose is flagged when its leave-one-out error exceeds this many times the
  // median of the others' and the minimum below (in rotation or in translation).
  double suspicious_factor = 3.0;
  double suspicious_min_translation = 0.001;  // m
  double suspicious_min_rotation_deg = 0.3;   // deg
  bool leave_one_out = true;                  // each pose predicted from the others (re-solves once per pose)
  int max_iterations = 100;                   // of the refinement
};

struct PoseResidual {
  // The measured target pose against the one predicted by P and Q.
  double rotation_deg = 0;
  double translation = 0;  // m
  // The same, P and Q solved without this pose (NaN when the rest cannot be solved).
  double leave_one_out_rotation_deg = 0;
  double leave_one_out_translation = 0;  // m
  bool suspicious = false;
};

// How well one closed form explains the pairs (refined: the candidates for its start).
struct MethodScore {
  std::string method;  // "tsai", ..., "shah", "li"
  double rms_rotation_deg = 0;
  double rms_translation = 0;  // m
  bool failed = false;         // OpenCV threw or returned no rotation
};

struct HandEyeResult {
  HandEyeSetup setup = HandEyeSetup::EyeInHand;
  HandEyeMethod method = HandEyeMethod::Refined;
  std::string start;  // refined: the closed form it started from
  // P: eye-in-hand the camera in the flange (flange = P * camera), eye-to-hand
  // the camera in the base (base = P * camera).
  Eigen::Isometry3d hand_eye = Eigen::Isometry3d::Identity();
  // Q: eye-in-hand the target in the base, eye-to-hand the target in the flange.
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  double rms_rotation_deg = 0;
  double rms_translation = 0;  // m
  int iterations = 0;          // of the refinement
  std::vector<PoseResidual> poses;
  std::vector<MethodScore> closed_forms;
  // The flange's motions between the poses: the largest rotation, and the
  // largest rotation across their main axis (deg; 0 = all about one axis).
  double largest_rotation_deg = 0, second_axis_rotation_deg = 0;
  std::vector<std::string> warnings;
};

// Throws Error (a message for the user) for fewer than 3 poses, non-finite
// numbers, translations beyond 20 m (millimetres?), rotations all about one
// axis or too small to tell one; CancelledError through `progress`.
HandEyeResult calibrateHandEye(const std::vector<PosePair>& pairs, const HandEyeOptions& options,
                               Progress* progress = nullptr);

// Only the transform (no report): P and Q by `options.method`.
struct HandEyeSolution {
  Eigen::Isometry3d hand_eye = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  std::string start;
  int iterations = 0;
  std::vector<MethodScore> closed_forms;
};
HandEyeSolution solveHandEye(const std::vector<PosePair>& pairs, const HandEyeOptions& options);

// The residual of pose pair `pair` under P (hand_eye) and Q (target).
PoseResidual poseResidual(const PosePair& pair, const Eigen::Isometry3d& hand_eye, const Eigen::Isometry3d& target,
                          HandEyeSetup setup);

}  // namespace seamline::calib
