#pragma once
// A virtual robot carrying the simulated camera on its flange (eye-in-hand), or
// holding a calibration target in front of a fixed camera (eye-to-hand), with
// the truth: the hand-eye transform. The flange poses the robot reports carry
// its noise; the camera sees from the true ones.
//
// Frames: the robot base; the scene's world (z up, the table top at z = 0) lies
// at base_from_world in it; the flange; the camera (x right, y down, z forward).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

#include "core/config.h"
#include "sim/simulator.h"

namespace seamline::sim {

// Gaussian noise of a pose: the root mean square length of the translation
// error (m) and of the rotation angle (deg); each axis has 1/sqrt(3) of it.
struct PoseNoise {
  double translation = 0;   // m
  double rotation_deg = 0;  // deg
};

// The pose with noise applied in its own frame: p * exp(noise).
Eigen::Isometry3d noisyPose(const Eigen::Isometry3d& p, const PoseNoise& noise, std::mt19937_64& rng);

struct VirtualRobot {
  // Where the scene's world frame lies in the robot base.
  Eigen::Isometry3d base_from_world = Eigen::Isometry3d::Identity();
  // The truth: the camera in the flange (flange = hand_eye * camera).
  Eigen::Isometry3d hand_eye = Eigen::Isometry3d::Identity();
  PoseNoise noise{0.00005, 0.01};  // a good industrial robot's repeatability: 0.05 mm, 0.01 deg

  // The flange pose (in the base) that puts the camera at `camera` (in the world).
  Eigen::Isometry3d flangeFor(const Camera& camera) const;
  // The camera of a flange pose, with the intrinsics of `intrinsics`.
  Camera cameraAt(const Eigen::Isometry3d& flange, const Camera& intrinsics) const;
};

// A capture of `scene` by the camera on the flange at `flange` (the true pose),
// with the intrinsics and noise of `params`: the cloud in the camera frame and
// the truth in that frame, as simulate() gives them.
SimOutput captureAtFlange(const VirtualRobot& robot, const Scene& scene, const SimParams& params,
                          const Eigen::Isometry3d& flange);

// A camera's pose in the world frame (camera to world), and back.
Eigen::Isometry3d worldFromCamera(const Camera& camera);
Camera withPose(const Camera& intrinsics, const Eigen::Isometry3d& world_from_camera);

// A default robot: the base 0.8 m from the part, turned, the camera 0.1 m in
// front of the flange and turned (so that no axis of the truth is trivial).
VirtualRobot makeVirtualRobot();

// Camera poses looking at `target` (world) from `distance_range` away, spread
// over the upper hemisphere and rolled about the view axis, so that the
// motions between them rotate about many axes. Seeded: the same seed, the same poses.
struct ViewSpread {
  int count = 15;
  // Around the target, from world +x; a robot reaches half a circle, not all of it.
  double min_azimuth_deg = -90, max_azimuth_deg = 90;
  double min_distance = 0.45, max_distance = 0.7;  // m
  double min_elevation_deg = 35, max_elevation_deg = 80;
  double max_roll_deg = 40;  // about the view axis
  double max_offset = 0.05;  // m: where the camera looks, around the target
  std::uint64_t seed = 1;
};
std::vector<Eigen::Isometry3d> spreadViews(const Eigen::Vector3d& target, const ViewSpread& spread);

// Simulated pose pairs of `handeye --pairs`: a target (a board) fixed in the
// world at `world_from_target`, seen from the views of `spread`.
struct PosePairSim {
  bool eye_to_hand = false;             // eye-to-hand: the camera fixed at `fixed_camera`, the target on the flange
  PoseNoise target_noise{0.0003, 0.1};  // the target's pose from its image: 0.3 mm, 0.1 deg
  ViewSpread spread;
  Eigen::Isometry3d world_from_target = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_fixed_camera = Eigen::Isometry3d::Identity();  // eye-to-hand
};
struct SimulatedPairs {
  std::vector<Eigen::Isometry3d> flange;  // as the robot reports them (noisy)
  std::vector<Eigen::Isometry3d> true_flange;
  std::vector<Eigen::Isometry3d> target;  // the target in the camera (noisy)
  // The truth: eye-in-hand the camera in the flange, eye-to-hand the camera in the base.
  Eigen::Isometry3d hand_eye = Eigen::Isometry3d::Identity();
  // Eye-in-hand the target in the base, eye-to-hand the target in the flange.
  Eigen::Isometry3d target_truth = Eigen::Isometry3d::Identity();
};
SimulatedPairs simulatePosePairs(const VirtualRobot& robot, const PosePairSim& sim);

}  // namespace seamline::sim
