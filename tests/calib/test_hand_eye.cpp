// Hand-eye calibration (issue 25) against the virtual robot's truth.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "calib/calibration_file.h"
#include "calib/hand_eye.h"
#include "calib/hand_eye_case.h"
#include "calib/hand_eye_io.h"
#include "calib/pose_math.h"
#include "core/errors.h"
#include "sim/virtual_robot.h"

namespace seamline {
namespace {

using calib::HandEyeMethod;
using calib::HandEyeOptions;
using calib::HandEyeSetup;
using calib::PosePair;

constexpr double kDeg = M_PI / 180.0;

sim::PosePairSim issueSim(std::uint64_t seed, bool eye_to_hand = false) {
  sim::PosePairSim s;
  s.spread.count = 15;
  s.spread.seed = seed;
  s.eye_to_hand = eye_to_hand;
  s.world_from_target.translation() = Eigen::Vector3d(0.02, -0.03, 0.0);
  s.world_from_fixed_camera.linear() =
      (Eigen::AngleAxisd(-2.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(2.2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  s.world_from_fixed_camera.translation() = Eigen::Vector3d(0.3, 0.4, 0.9);
  return s;  // robot noise 0.05 mm / 0.01 deg (the robot's), target 0.3 mm / 0.1 deg: the issue's
}

using seamline::testing::posePairsOf;

struct Error2 {
  double deg = 0, mm = 0;
};
Error2 errorOf(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const calib::PoseDifference d = calib::poseDifference(estimate, truth);
  return {d.rotation / kDeg, d.translation * 1000};
}

HandEyeOptions options(HandEyeMethod m, HandEyeSetup setup = HandEyeSetup::EyeInHand) {
  HandEyeOptions o;
  o.method = m;
  o.setup = setup;
  return o;
}

TEST(HandEye, ExactPairsGiveTheTruthWithEveryMethod) {
  sim::VirtualRobot exact = sim::makeVirtualRobot();
  exact.noise = {};
  for (bool eyeToHand : {false, true}) {
    sim::PosePairSim s = issueSim(3, eyeToHand);
    s.target_noise = {};
    const sim::SimulatedPairs data = sim::simulatePosePairs(exact, s);
    for (HandEyeMethod m : {HandEyeMethod::Tsai, HandEyeMethod::Park, HandEyeMethod::Horaud, HandEyeMethod::Andreff,
                            HandEyeMethod::Daniilidis, HandEyeMethod::Refined}) {
      // OpenCV 4.6's Tsai and Daniilidis fail on motions near 180 deg (and on
      // the sign of a quaternion), even on exact data: opencv/opencv#24871,
      // fixed after 4.6 by #24897. The eye-to-hand poses here have such motions.
      if (eyeToHand && (m == HandEyeMethod::Tsai || m == HandEyeMethod::Daniilidis)) continue;
      const auto setup = eyeToHand ? HandEyeSetup::EyeToHand : HandEyeSetup::EyeInHand;
      const calib::HandEyeSolution r = calib::solveHandEye(posePairsOf(data), options(m, setup));
      const Error2 e = errorOf(r.hand_eye, data.hand_eye);
      EXPECT_LT(e.deg, 1e-5) << calib::methodName(m) << (eyeToHand ? " eye-to-hand" : "");
      EXPECT_LT(e.mm, 1e-4) << calib::methodName(m) << (eyeToHand ? " eye-to-hand" : "");
    }
  }
}

// The issue's accuracy: 15 poses, robot 0.05 mm / 0.01 deg, target 0.3 mm / 0.1 deg.
// Over several seeds the refined solution is within 0.1 deg and 1 mm every time,
// and on average at least as accurate as the best closed form.
void checkAccuracy(bool eye_to_hand) {
  const sim::VirtualRobot robot = sim::makeVirtualRobot();
  const HandEyeSetup setup = eye_to_hand ? HandEyeSetup::EyeToHand : HandEyeSetup::EyeInHand;
  const HandEyeMethod closed[] = {HandEyeMethod::Tsai, HandEyeMethod::Park, HandEyeMethod::Horaud,
                                  HandEyeMethod::Andreff, HandEyeMethod::Daniilidis};
  double refinedDeg = 0, refinedMm = 0;
  double closedDeg[5] = {}, closedMm[5] = {};
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    const sim::SimulatedPairs data = sim::simulatePosePairs(robot, issueSim(seed, eye_to_hand));
    const auto pairs = posePairsOf(data);
    const calib::HandEyeSolution r = calib::solveHandEye(pairs, options(HandEyeMethod::Refined, setup));
    const Error2 e = errorOf(r.hand_eye, data.hand_eye);
    EXPECT_LT(e.deg, 0.1) << "seed " << seed;
    EXPECT_LT(e.mm, 1.0) << "seed " << seed;
    refinedDeg += e.deg / seeds;
    refinedMm += e.mm / seeds;
    for (int k = 0; k < 5; ++k) {
      const Error2 c = errorOf(calib::solveHandEye(pairs, options(closed[k], setup)).hand_eye, data.hand_eye);
      closedDeg[k] += c.deg / seeds;
      closedMm[k] += c.mm / seeds;
    }
  }
  const double bestDeg = *std::min_element(closedDeg, closedDeg + 5),
               bestMm = *std::min_element(closedMm, closedMm + 5);
  std::printf("%s, mean of %d seeds: refined %.4f deg %.3f mm; best closed form %.4f deg %.3f mm\n",
              eye_to_hand ? "eye-to-hand" : "eye-in-hand", seeds, refinedDeg, refinedMm, bestDeg, bestMm);
  for (int k = 0; k < 5; ++k)
    std::printf("  %-10s %.4f deg %.3f mm\n", calib::methodName(closed[k]), closedDeg[k], closedMm[k]);
  EXPECT_LE(refinedDeg, bestDeg);
  EXPECT_LE(refinedMm, bestMm);
}

TEST(HandEye, EyeInHandWithinATenthOfADegreeAndAMillimetreAndBeatsTheClosedForms) { checkAccuracy(false); }
TEST(HandEye, EyeToHandWithinATenthOfADegreeAndAMillimetreAndBeatsTheClosedForms) { checkAccuracy(true); }

TEST(HandEye, ReportHasResidualsLeaveOneOutAndFlagsABadPose) {
  const sim::SimulatedPairs data = sim::simulatePosePairs(sim::makeVirtualRobot(), issueSim(4));
  auto pairs = posePairsOf(data);
  pairs[6].target.translation() += Eigen::Vector3d(0.004, -0.003, 0.0);  // 5 mm off: a bad reading
  const calib::HandEyeResult r = calib::calibrateHandEye(pairs, options(HandEyeMethod::Refined));
  ASSERT_EQ(r.poses.size(), pairs.size());
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    EXPECT_GE(r.poses[i].leave_one_out_translation, r.poses[i].translation * 0.5) << i;
    EXPECT_EQ(r.poses[i].suspicious, i == 6) << "pose " << i + 1;
  }
  bool named = false;
  for (const auto& w : r.warnings) named = named || w.find("pose pair 7 ") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_EQ(r.closed_forms.size(), 7u);  // the five AX = XB forms and Shah's and Li's
  EXPECT_FALSE(r.start.empty());
}

TEST(HandEye, DegeneratePosesGiveAMessage) {
  const sim::VirtualRobot robot = sim::makeVirtualRobot();
  const sim::SimulatedPairs data = sim::simulatePosePairs(robot, issueSim(5));
  auto pairs = posePairsOf(data);
  auto message = [](const std::vector<PosePair>& p) {
    try {
      calib::calibrateHandEye(p, HandEyeOptions{});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({pairs[0], pairs[1]}).find("at least 3 pose pairs"), std::string::npos);
  // Every flange pose a turn of the first about one axis (a turntable).
  std::vector<PosePair> oneAxis;
  for (int k = 0; k < 8; ++k) {
    Eigen::Isometry3d f = data.true_flange[0];
    f.linear() =
        f.linear() * Eigen::AngleAxisd(k * 0.3, Eigen::Vector3d(0.2, 0.3, 0.9).normalized()).toRotationMatrix();
    const Eigen::Isometry3d target = (f * robot.hand_eye).inverse() * data.target_truth;
    oneAxis.push_back({f, target});
  }
  EXPECT_NE(message(oneAxis).find("two different axes"), std::string::npos) << message(oneAxis);
  std::vector<PosePair> still(5, pairs[0]);
  EXPECT_NE(message(still).find("rotate"), std::string::npos) << message(still);
  auto nan = pairs;
  nan[2].flange.translation().x() = std::nan("");
  EXPECT_NE(message(nan).find("not finite"), std::string::npos);
  auto mm = pairs;
  for (auto& p : mm) p.flange.translation() *= 1000;
  EXPECT_NE(message(mm).find("metres"), std::string::npos);
}

TEST(HandEyeFiles, PosePairsCsvRoundTripAndBadRows) {
  const sim::SimulatedPairs data = sim::simulatePosePairs(sim::makeVirtualRobot(), issueSim(6));
  const auto pairs = posePairsOf(data);
  const std::string text = "# a comment\n" + calib::formatPosePairsCsv(pairs);
  const auto back = calib::parsePosePairsCsv(text, "p.csv");
  ASSERT_EQ(back.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_LT(errorOf(back[i].flange, pairs[i].flange).mm, 1e-5);
    EXPECT_LT(errorOf(back[i].target, pairs[i].target).deg, 1e-6);
  }
  auto error = [](const std::string& t) {
    try {
      calib::parsePosePairsCsv(t, "p.csv");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("0,0,0,1.2,0,0,0,0,0,1,1,0,0,0\n").find("length 1.2"), std::string::npos);
  EXPECT_NE(error("0,0,0,1,0,0,0,0,0,1,1,0,0\n").find("14 columns"), std::string::npos);
  EXPECT_NE(error("0,0,0,1,0,0,0,0,0,1,1,0,0,0\n0,0,nan,1,0,0,0,0,0,1,1,0,0,0\n").find("line 2"), std::string::npos);
  EXPECT_NE(error("0,0,0,1,0,0,0,0,zero,1,1,0,0,0\n").find("line 1"), std::string::npos)
      << error("0,0,0,1,0,0,0,0,zero,1,1,0,0,0\n");
  const auto flange = calib::parseFlangePosesCsv(calib::formatFlangePosesCsv(data.flange), "f.csv");
  ASSERT_EQ(flange.size(), data.flange.size());
  EXPECT_THROW(calib::parseFlangePosesCsv("1,2,3,0,0,0,0\n", "f.csv"), Error);
}

TEST(HandEyeFiles, YamlReadsBackAndIsNoSensorToRobotCalibration) {
  const sim::SimulatedPairs data = sim::simulatePosePairs(sim::makeVirtualRobot(), issueSim(7));
  HandEyeOptions o;
  o.leave_one_out = false;
  const calib::HandEyeResult r = calib::calibrateHandEye(posePairsOf(data), o);
  const std::string yaml = calib::formatHandEyeYaml(r);
  const calib::HandEyeFile f = calib::parseHandEyeText(yaml, "h.yaml");
  EXPECT_EQ(f.setup, HandEyeSetup::EyeInHand);
  EXPECT_LT(errorOf(f.hand_eye, r.hand_eye).mm, 1e-6);
  EXPECT_LT(errorOf(f.hand_eye, r.hand_eye).deg, 1e-6);
  // An eye-in-hand transform maps into the flange, not the base: refused as a calibration.
  try {
    calib::parseCalibrationText(yaml, "h.yaml");
    ADD_FAILURE() << "an eye-in-hand file was read as a sensor-to-robot calibration";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("eye-in-hand"), std::string::npos);
  }
  o.setup = HandEyeSetup::EyeToHand;
  const sim::SimulatedPairs fixed = sim::simulatePosePairs(sim::makeVirtualRobot(), issueSim(7, true));
  const std::string y2 = calib::formatHandEyeYaml(calib::calibrateHandEye(posePairsOf(fixed), o));
  EXPECT_NO_THROW(calib::parseCalibrationText(y2, "e.yaml"));  // a fixed camera in the base: a calibration
  EXPECT_THROW(calib::parseHandEyeText("rotation: [[1,0,0],[0,1,0],[0,0,1]]\ntranslation: [0,0,0]\n", "c.yaml"), Error);
}

}  // namespace
}  // namespace seamline
