#pragma once
// The issue's simulated pose pairs (15 poses of the virtual robot; robot noise
// 0.05 mm / 0.01 deg, the target's pose 0.3 mm / 0.1 deg), shared by the CLI's,
// the workbench's and the docs-images tests so that they run on the same data.
#include <cstdint>
#include <vector>

#include "calib/hand_eye.h"
#include "sim/virtual_robot.h"

namespace seamline::testing {

// Eye-to-hand: the camera fixed above the table, turned so that no axis is trivial.
inline sim::SimulatedPairs issuePosePairs(bool eye_to_hand, std::uint64_t seed) {
  sim::PosePairSim s;
  s.spread.seed = seed;
  s.eye_to_hand = eye_to_hand;
  s.world_from_fixed_camera.linear() =
      (Eigen::AngleAxisd(-2.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(2.2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  s.world_from_fixed_camera.translation() = Eigen::Vector3d(0.3, 0.4, 0.9);
  return sim::simulatePosePairs(sim::makeVirtualRobot(), s);
}

// The pairs as the engine and the pairs CSV take them: the reported flange, the target seen.
inline std::vector<calib::PosePair> posePairsOf(const sim::SimulatedPairs& d) {
  std::vector<calib::PosePair> pairs;
  for (std::size_t i = 0; i < d.flange.size(); ++i) pairs.push_back({d.flange[i], d.target[i]});
  return pairs;
}

}  // namespace seamline::testing
