// seamline-cli handeye run as a process (issue 25): pose pairs and chessboard
// images from the virtual robot, the result against its truth.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "calib/hand_eye_case.h"
#include "calib/hand_eye_io.h"
#include "calib/pose_math.h"
#include "e2e/cli_run.h"
#include "sim/chessboard.h"
#include "sim/scenes.h"
#include "sim/virtual_robot.h"

namespace {

using seamline::e2e::CliRun;
using seamline::e2e::slurp;
using seamline::e2e::write;
namespace calib = seamline::calib;
namespace sim = seamline::sim;

constexpr double kDeg = M_PI / 180.0;

std::string dir() { return seamline::e2e::dir("seamline-handeye-"); }
CliRun cli(const std::string& args) { return seamline::e2e::runCli(dir(), args); }

using seamline::testing::issuePosePairs;

std::string pairsCsv(const sim::SimulatedPairs& d) {
  return "# simulated by the virtual robot\n" + calib::formatPosePairsCsv(seamline::testing::posePairsOf(d));
}

void expectNear(const std::string& yaml, const Eigen::Isometry3d& truth, double deg, double mm) {
  const calib::HandEyeFile f = calib::readHandEyeFile(yaml);
  const calib::PoseDifference d = calib::poseDifference(f.hand_eye, truth);
  EXPECT_LT(d.rotation / kDeg, deg);
  EXPECT_LT(d.translation * 1000, mm);
}

// Other tools are written against the design's synopsis: --help and the man page show it.
TEST(CliHandEye, HelpAndManPageShowTheDesignsSpellings) {
  const CliRun r = cli("--help");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line :
       {"seamline-cli handeye --pairs POSES.csv -o HANDEYE.yaml [--method tsai|park|horaud|andreff|daniilidis|refined]",
        "seamline-cli handeye --images DIR --flange-poses FLANGE.csv -o HANDEYE.yaml [--board WxH:SQUARE_M]",
        "seamline-cli merge CLOUD CLOUD... --flange-poses FLANGE.csv --hand-eye HANDEYE.yaml -o MERGED.pcd"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line;
  const std::string man = slurp(std::string(SEAMLINE_SOURCE_DIR) + "/docs/man/seamline-cli.1");
  EXPECT_NE(man.find(".B seamline\\-cli handeye \\-\\-pairs"), std::string::npos);
  EXPECT_NE(man.find(".B seamline\\-cli merge"), std::string::npos);
}

TEST(CliHandEye, PairsGiveTheCameraOnTheFlangeWithTheReport) {
  const sim::SimulatedPairs d = issuePosePairs(false, 2);
  write(dir() + "/pairs.csv", pairsCsv(d));
  const CliRun r = cli("handeye --pairs " + dir() + "/pairs.csv -o " + dir() + "/he.yaml --json " + dir() + "/he.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("leave-one-out"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + dir() + "/he.yaml"), std::string::npos) << r.out;
  expectNear(dir() + "/he.yaml", d.hand_eye, 0.1, 1.0);
  const auto j = nlohmann::json::parse(slurp(dir() + "/he.json"));
  EXPECT_EQ(j["kind"], "eye_in_hand");
  EXPECT_EQ(j["method"], "refined");
  EXPECT_EQ(j["pose_pairs"].size(), 15u);
  EXPECT_EQ(j["closed_forms"].size(), 7u);
  for (const char* k : {"rotation", "translation", "quaternion", "scale", "rms", "rms_rotation_deg", "target",
                        "motions", "warnings", "timings_ms"})
    EXPECT_TRUE(j.contains(k)) << k;
  // The file is no sensor-to-robot calibration: detect-edges refuses it.
  const CliRun e = cli("detect-edges " + std::string(SEAMLINE_SOURCE_DIR) + "/data/samples/tjoint_kinect.pcd -o " +
                       dir() + "/l.txt --calibration " + dir() + "/he.yaml");
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.err.find("eye-in-hand"), std::string::npos) << e.err;
}

TEST(CliHandEye, EyeToHandAndAClosedForm) {
  const sim::SimulatedPairs d = issuePosePairs(true, 3);
  write(dir() + "/pairs.csv", pairsCsv(d));
  const CliRun r = cli("handeye --pairs " + dir() + "/pairs.csv -o " + dir() + "/fixed.yaml --eye-to-hand");
  ASSERT_EQ(r.code, 0) << r.err;
  expectNear(dir() + "/fixed.yaml", d.hand_eye, 0.1, 1.0);
  EXPECT_NE(slurp(dir() + "/fixed.yaml").find("kind: eye_to_hand"), std::string::npos);
  // An eye-to-hand result is the fixed camera in the base: a calibration detect-edges takes.
  const CliRun e = cli("detect-edges " + std::string(SEAMLINE_SOURCE_DIR) + "/data/samples/tjoint_kinect.pcd -o " +
                       dir() + "/l.txt --calibration " + dir() + "/fixed.yaml");
  EXPECT_EQ(e.code, 0) << e.err;
  const CliRun p =
      cli("handeye --pairs " + dir() + "/pairs.csv -o " + dir() + "/park.yaml --eye-to-hand --method park");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(slurp(dir() + "/park.yaml").find("method: park"), std::string::npos);
  expectNear(dir() + "/park.yaml", d.hand_eye, 0.3, 3.0);
}

// Chessboard images from the virtual robot, one without the board: it is
// reported and left out; the rest give the camera within 0.2 deg and 2 mm.
TEST(CliHandEye, ChessboardImagesGiveTheCameraOnTheFlange) {
  const sim::Scene scene = sim::makeScene("tjoint", true);
  const sim::VirtualRobot robot = sim::makeVirtualRobot();
  const sim::ChessboardTarget board = sim::boardOnTable({-0.1, -0.22, 0.001});
  const Eigen::Vector3d centre = board.world_from_board * Eigen::Vector3d(0.1, 0.0625, 0);
  sim::ViewSpread spread;
  spread.count = 12;
  spread.seed = 31;
  std::vector<Eigen::Isometry3d> views = sim::spreadViews(centre, spread);
  Eigen::Isometry3d away = views[4];
  away.linear() =
      away.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // at the ceiling
  views.insert(views.begin() + 5, away);
  const std::string images = dir() + "/images";
  mkdir(images.c_str(), 0755);
  std::mt19937_64 rng(8);
  std::vector<Eigen::Isometry3d> flange;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const sim::Camera cam = sim::withPose(sim::Camera{}, views[i]);
    sim::ImageNoise noise;
    noise.seed = i + 1;
    const sim::ColourImage img = sim::renderChessboard(&scene, board, cam, noise);
    cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<seamline::Rgb*>(img.pixels.data())), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    ASSERT_TRUE(cv::imwrite(images + "/pose" + std::to_string(i + 1) + ".png", bgr));  // pose10 after pose9
    flange.push_back(sim::noisyPose(robot.flangeFor(cam), robot.noise, rng));
  }
  write(dir() + "/flange.csv", calib::formatFlangePosesCsv(flange));
  write(dir() + "/colour.yaml", "width: 640\nheight: 480\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\n");
  const CliRun r =
      cli("handeye --images " + images + " --flange-poses " + dir() + "/flange.csv --intrinsics " + dir() +
          "/colour.yaml -o " + dir() + "/he.yaml --json " + dir() + "/he.json --write-pairs " + dir() + "/found.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("pose6.png' left out: no 9x6 chessboard found"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("12 pose pairs from 13 images"), std::string::npos) << r.out;
  expectNear(dir() + "/he.yaml", robot.hand_eye, 0.2, 2.0);
  const auto j = nlohmann::json::parse(slurp(dir() + "/he.json"));
  ASSERT_EQ(j["images"].size(), 13u);
  EXPECT_FALSE(j["images"][5]["found"].get<bool>());
  EXPECT_EQ(calib::readPosePairsCsv(dir() + "/found.csv").size(), 12u);
}

}  // namespace
