#pragma once
// The two-sided capture of the T joint by the camera on the virtual
// robot's flange, shared by the merge tests and the ICP benchmark.
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/config.h"
#include "sim/scenes.h"
#include "sim/simulator.h"
#include "sim/virtual_robot.h"

namespace seamline::testing {

struct TwoSided {
  sim::VirtualRobot robot;
  sim::Scene scene;
  std::vector<PointCloud> clouds;               // camera frames
  std::vector<Eigen::Isometry3d> true_flange;   // where the robot really was
  std::vector<Eigen::Isometry3d> noisy_flange;  // what it reports (0.05 mm / 0.01 deg)
};

// Two captures of `scene` from azimuths `a0` and `a1` (from the side its seams
// face), Kinect at 0.75 m, 55 deg elevation, by the camera on the flange.
inline TwoSided twoViews(const std::string& scene, double a0, double a1, std::uint64_t seed) {
  TwoSided t;
  t.robot = sim::makeVirtualRobot();
  t.scene = sim::makeScene(scene, true);
  std::mt19937_64 rng(seed);
  for (double azimuth : {a0, a1}) {
    SimParams p;
    p.azimuth_deg = azimuth;
    p.seed = seed + static_cast<std::uint64_t>(azimuth + 360);
    const Eigen::Isometry3d flange = t.robot.flangeFor(sim::makeCamera(p, t.scene));
    t.clouds.push_back(sim::captureAtFlange(t.robot, t.scene, p, flange).cloud);
    t.true_flange.push_back(flange);
    t.noisy_flange.push_back(sim::noisyPose(flange, t.robot.noise, rng));
  }
  return t;
}

// The T joint from both sides of its web, both views seeing the ends on one side.
inline TwoSided twoSidedTJoint(std::uint64_t seed) { return twoViews("tjoint", 45, 135, seed); }

// A view misplaced in the base by `mm` and `deg` (about an axis through `centre`).
inline Eigen::Isometry3d misplacement(const Eigen::Vector3d& centre, double mm, double deg, const Eigen::Vector3d& axis,
                                      const Eigen::Vector3d& direction) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()).toRotationMatrix();
  m.translation() = centre - m.linear() * centre + 0.001 * mm * direction.normalized();
  return m;
}

}  // namespace seamline::testing
