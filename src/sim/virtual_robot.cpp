#include "sim/virtual_robot.h"
#include "core/angles.h"

#include <cmath>

namespace seamline::sim {

namespace {

Eigen::Matrix3d rotationFromVector(const Eigen::Vector3d& v) {
  const double a = v.norm();
  return a < 1e-300 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, v / a).toRotationMatrix();
}

// Camera axes looking from `eye` at `at`, rolled about the view axis: x right,
// y down, z forward, as makeCamera builds them.
Eigen::Matrix3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& at, double roll) {
  const Eigen::Vector3d forward = (at - eye).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(forward.dot(up)) > 0.999) up = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d x = forward.cross(up).normalized();
  const Eigen::Vector3d y = forward.cross(x);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = forward;
  return R * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

Eigen::Isometry3d noisyPose(const Eigen::Isometry3d& p, const PoseNoise& noise, std::mt19937_64& rng) {
  // The noise's size is the rms length of the error: each axis gets 1/sqrt(3) of it.
  std::normal_distribution<double> gauss(0.0, 1.0 / std::sqrt(3.0));
  Eigen::Vector3d dt, dr;
  for (int k = 0; k < 3; ++k) dt[k] = noise.translation * gauss(rng);
  for (int k = 0; k < 3; ++k) dr[k] = noise.rotation_deg * kDeg * gauss(rng);
  Eigen::Isometry3d out = p;
  out.linear() = rotationFromVector(dr) * p.linear();
  out.translation() = p.translation() + dt;
  return out;
}

Eigen::Isometry3d worldFromCamera(const Camera& camera) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = camera.world_from_camera;
  p.translation() = camera.eye;
  return p;
}

Camera withPose(const Camera& intrinsics, const Eigen::Isometry3d& world_from_camera) {
  Camera c = intrinsics;
  c.world_from_camera = world_from_camera.linear();
  c.eye = world_from_camera.translation();
  return c;
}

Eigen::Isometry3d VirtualRobot::flangeFor(const Camera& camera) const {
  return base_from_world * worldFromCamera(camera) * hand_eye.inverse();
}

Camera VirtualRobot::cameraAt(const Eigen::Isometry3d& flange, const Camera& intrinsics) const {
  return withPose(intrinsics, base_from_world.inverse() * flange * hand_eye);
}

SimOutput captureAtFlange(const VirtualRobot& robot, const Scene& scene, const SimParams& params,
                          const Eigen::Isometry3d& flange) {
  return simulate(scene, params, robot.cameraAt(flange, makeCamera(params, scene)));
}

VirtualRobot makeVirtualRobot() {
  VirtualRobot r;
  r.base_from_world.linear() = Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.base_from_world.translation() = Eigen::Vector3d(0.8, 0.1, -0.2);
  // The camera 10 cm in front of the flange and to one side, turned about all
  // three axes, as a bracket on a real flange places it.
  r.hand_eye.linear() =
      (Eigen::AngleAxisd(88 * kDeg, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(6 * kDeg, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(-4 * kDeg, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  r.hand_eye.translation() = Eigen::Vector3d(0.035, -0.06, 0.105);
  return r;
}

std::vector<Eigen::Isometry3d> spreadViews(const Eigen::Vector3d& target, const ViewSpread& s) {
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<Eigen::Isometry3d> views;
  for (int k = 0; k < s.count; ++k) {
    // Azimuths stratified around the circle, the rest uniform in its range.
    const double az =
        (s.min_azimuth_deg + (k + uni(rng)) / std::max(1, s.count) * (s.max_azimuth_deg - s.min_azimuth_deg)) * kDeg;
    const double el = (s.min_elevation_deg + uni(rng) * (s.max_elevation_deg - s.min_elevation_deg)) * kDeg;
    const double d = s.min_distance + uni(rng) * (s.max_distance - s.min_distance);
    const double roll = (2 * uni(rng) - 1) * s.max_roll_deg * kDeg;
    const Eigen::Vector3d at = target + s.max_offset * Eigen::Vector3d(2 * uni(rng) - 1, 2 * uni(rng) - 1, 0);
    const Eigen::Vector3d eye =
        at + d * Eigen::Vector3d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = lookAt(eye, at, roll);
    p.translation() = eye;
    views.push_back(p);
  }
  return views;
}

SimulatedPairs simulatePosePairs(const VirtualRobot& robot, const PosePairSim& sim) {
  SimulatedPairs out;
  // One generator for the robot and the target noise, after the views' own.
  std::mt19937_64 rng(sim.spread.seed ^ 0x9e3779b97f4a7c15ULL);
  if (!sim.eye_to_hand) {
    out.hand_eye = robot.hand_eye;
    out.target_truth = robot.base_from_world * sim.world_from_target;
    for (const auto& view : spreadViews(sim.world_from_target.translation(), sim.spread)) {
      const Eigen::Isometry3d flange = robot.base_from_world * view * robot.hand_eye.inverse();
      out.true_flange.push_back(flange);
      out.flange.push_back(noisyPose(flange, robot.noise, rng));
      out.target.push_back(noisyPose(view.inverse() * sim.world_from_target, sim.target_noise, rng));
    }
    return out;
  }
  // Eye-to-hand: the camera is fixed, the robot holds the target (robot.hand_eye
  // is then where the target sits on the flange) and shows it to the camera
  // from the spread's views, taken relative to the target.
  const Eigen::Isometry3d baseFromCamera = robot.base_from_world * sim.world_from_fixed_camera;
  out.hand_eye = baseFromCamera;
  out.target_truth = robot.hand_eye;
  for (const auto& view : spreadViews(Eigen::Vector3d::Zero(), sim.spread)) {
    // view: the camera in the target's frame.
    const Eigen::Isometry3d cameraFromTarget = view.inverse();
    const Eigen::Isometry3d flange = baseFromCamera * cameraFromTarget * robot.hand_eye.inverse();
    out.true_flange.push_back(flange);
    out.flange.push_back(noisyPose(flange, robot.noise, rng));
    out.target.push_back(noisyPose(cameraFromTarget, sim.target_noise, rng));
  }
  return out;
}

}  // namespace seamline::sim
