// The chessboard's pose from simulated colour images, and hand-eye calibration
// from them (issue 25), against the virtual robot's truth.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "calib/board_detection.h"
#include "calib/hand_eye.h"
#include "calib/pose_math.h"
#include "core/errors.h"
#include "sim/chessboard.h"
#include "sim/scenes.h"
#include "sim/virtual_robot.h"

namespace seamline {
namespace {

constexpr double kDeg = M_PI / 180.0;

sim::Camera kinectColour() {
  sim::Camera c;  // 640 x 480, 525 px: the Kinect's colour camera
  return c;
}

calib::CameraIntrinsics intrinsicsOf(const sim::Camera& c) {
  calib::CameraIntrinsics k;
  k.width = c.width;
  k.height = c.height;
  k.fx = c.fx;
  k.fy = c.fy;
  k.cx = c.cx;
  k.cy = c.cy;
  return k;
}

// The board next to the T joint, on the table.
sim::ChessboardTarget board() { return sim::boardOnTable({-0.1, -0.22, 0.001}); }

Eigen::Vector3d boardCentre(const sim::ChessboardTarget& b) {
  return b.world_from_board * Eigen::Vector3d((b.cols - 1) * b.square / 2, (b.rows - 1) * b.square / 2, 0);
}

calib::BoardView detect(const sim::Scene& scene, const sim::ChessboardTarget& b, const sim::Camera& cam,
                        std::uint64_t seed) {
  sim::ImageNoise noise;
  noise.seed = seed;
  const sim::ColourImage img = sim::renderChessboard(&scene, b, cam, noise);
  calib::Board cb;
  cb.cols = b.cols;
  cb.rows = b.rows;
  cb.square = b.square;
  return calib::detectBoard(img.pixels, img.width, img.height, cb, intrinsicsOf(cam));
}

TEST(BoardDetection, BoardPoseMatchesTheTruthWhicheverWayItIsTurned) {
  const sim::Scene scene = sim::makeScene("tjoint", true);
  sim::ViewSpread spread;
  spread.count = 3;
  spread.seed = 11;
  sim::ChessboardTarget b = board();
  for (int turned = 0; turned < 2; ++turned) {
    if (turned) {  // the same board turned by 180 deg about its centre: its frame turns with it
      const Eigen::Vector3d c = boardCentre(b);
      Eigen::Isometry3d spin = Eigen::Isometry3d::Identity();
      spin.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      spin.translation() = c - spin.linear() * c;
      b.world_from_board = spin * b.world_from_board;
    }
    for (const auto& view : sim::spreadViews(boardCentre(b), spread)) {
      const sim::Camera cam = sim::withPose(kinectColour(), view);
      const calib::BoardView v = detect(scene, b, cam, 3);
      ASSERT_TRUE(v.found) << v.reason;
      const Eigen::Isometry3d truth = view.inverse() * b.world_from_board;
      const calib::PoseDifference d = calib::poseDifference(v.target, truth);
      EXPECT_LT(d.rotation / kDeg, 0.3) << "turned " << turned;
      EXPECT_LT(d.translation, 0.002) << "turned " << turned;
      EXPECT_LT(v.reprojection_px, 0.5);
    }
  }
}

TEST(BoardDetection, AnImageWithoutTheBoardIsReportedNotAnError) {
  const sim::Scene scene = sim::makeScene("tjoint", true);
  sim::ChessboardTarget b = board();
  b.world_from_board.translation() += Eigen::Vector3d(2.0, 0, 0);  // far out of view
  const sim::Camera cam = sim::withPose(kinectColour(), sim::spreadViews({0, 0, 0}, {}).front());
  const calib::BoardView v = detect(scene, b, cam, 1);
  EXPECT_FALSE(v.found);
  EXPECT_NE(v.reason.find("no 9x6 chessboard"), std::string::npos);
  calib::CameraIntrinsics k = intrinsicsOf(cam);
  k.width = 1280;
  EXPECT_THROW(calib::detectBoard(std::vector<Rgb>(640 * 480), 640, 480, {}, k), Error);
}

TEST(BoardDetection, BoardAndIntrinsicsArguments) {
  const calib::Board b = calib::parseBoard("7x4:0.03");
  EXPECT_EQ(b.cols, 7);
  EXPECT_EQ(b.rows, 4);
  EXPECT_DOUBLE_EQ(b.square, 0.03);
  EXPECT_THROW(calib::parseBoard("8x6:0.025"), Error);  // looks the same turned by 180 deg
  EXPECT_THROW(calib::parseBoard("9x6"), Error);
  EXPECT_THROW(calib::parseBoard("9x6:-1"), Error);
  const auto k =
      calib::parseIntrinsicsText("color: {width: 640, height: 480, fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n", "i");
  EXPECT_EQ(k.width, 640);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_THROW(calib::parseIntrinsicsText("fx: 525\n", "i"), Error);
  EXPECT_THROW(calib::parseIntrinsicsText("{width: 640, height: 480, fx: 0, fy: 525, cx: 1, cy: 1}", "i"), Error);
}

// The accuracy from images: 15 poses, the robot's noise on the flange
// poses: within 0.2 deg and 2 mm of the true camera-in-flange.
TEST(BoardDetection, HandEyeFromFifteenImagesWithinTwoTenthsOfADegreeAndTwoMillimetres) {
  const sim::Scene scene = sim::makeScene("tjoint", true);
  const sim::VirtualRobot robot = sim::makeVirtualRobot();
  const sim::ChessboardTarget b = board();
  sim::ViewSpread spread;
  spread.count = 15;
  spread.seed = 21;
  std::mt19937_64 rng(5);
  std::vector<calib::PosePair> pairs;
  for (const auto& view : sim::spreadViews(boardCentre(b), spread)) {
    const sim::Camera cam = sim::withPose(kinectColour(), view);
    const calib::BoardView v = detect(scene, b, cam, pairs.size() + 1);
    ASSERT_TRUE(v.found) << v.reason;
    pairs.push_back({sim::noisyPose(robot.flangeFor(cam), robot.noise, rng), v.target});
  }
  calib::HandEyeOptions o;
  o.leave_one_out = false;
  const calib::HandEyeResult r = calib::calibrateHandEye(pairs, o);
  const calib::PoseDifference d = calib::poseDifference(r.hand_eye, robot.hand_eye);
  std::printf("from 15 images: %.4f deg, %.3f mm (rms %.3f mm, %.4f deg; start %s)\n", d.rotation / kDeg,
              d.translation * 1000, r.rms_translation * 1000, r.rms_rotation_deg, r.start.c_str());
  EXPECT_LT(d.rotation / kDeg, 0.2);
  EXPECT_LT(d.translation, 0.002);
}

}  // namespace
}  // namespace seamline
