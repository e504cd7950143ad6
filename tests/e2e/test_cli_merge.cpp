// seamline-cli merge run as a process (issue 25): the eye-in-hand workflow from
// pose pairs to the seams of a part scanned from both sides, against the
// virtual robot's and the simulator's truth.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "calib/hand_eye_case.h"
#include "calib/hand_eye_io.h"
#include "calib/pose_math.h"
#include "core/cloud_io.h"
#include "e2e/cli_run.h"
#include "registration/merge_scene.h"

namespace {

using seamline::e2e::CliRun;
using seamline::e2e::slurp;
using seamline::e2e::write;
namespace calib = seamline::calib;
namespace sim = seamline::sim;

std::string dir() { return seamline::e2e::dir("seamline-merge-"); }
CliRun cli(const std::string& args) { return seamline::e2e::runCli(dir(), args); }

// The clouds and the flange poses on disk; returns the clouds' paths.
std::string writeCaptures(const seamline::testing::TwoSided& t, const std::vector<Eigen::Isometry3d>& flange) {
  std::string paths;
  for (std::size_t k = 0; k < t.clouds.size(); ++k) {
    const std::string p = dir() + "/view" + std::to_string(k + 1) + ".pcd";
    seamline::saveCloudPcd(t.clouds[k], p);
    paths += p + " ";
  }
  write(dir() + "/flange.csv", calib::formatFlangePosesCsv(flange));
  return paths;
}

// The virtual robot's camera calibrated through the CLI from simulated pose pairs.
void calibrateRobot(const sim::VirtualRobot& robot) {
  const sim::SimulatedPairs d = sim::simulatePosePairs(robot, sim::PosePairSim{});
  write(dir() + "/pairs.csv", calib::formatPosePairsCsv(seamline::testing::posePairsOf(d)));
  const CliRun r = cli("handeye --pairs " + dir() + "/pairs.csv -o " + dir() + "/handeye.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
}

// From pose pairs to both fillets of the T joint seen from its two sides: the
// hand-eye transform calibrated by the CLI, noisy flange poses, merge, detect-edges.
TEST(CliMerge, TheTJointFromBothSidesGivesBothFilletsInTheRobotBase) {
  const seamline::testing::TwoSided t = seamline::testing::twoSidedTJoint(3);
  calibrateRobot(t.robot);
  const std::string clouds = writeCaptures(t, t.noisy_flange);
  const CliRun m = cli("merge " + clouds + "--flange-poses " + dir() + "/flange.csv --hand-eye " + dir() +
                       "/handeye.yaml -o " + dir() + "/merged.pcd --json " + dir() + "/merge.json");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("2 views"), std::string::npos) << m.out;
  const seamline::PointCloud merged = seamline::loadCloud(dir() + "/merged.pcd");
  ASSERT_EQ(merged.views.size(), 2u) << "each point keeps its capture's sensor position";
  for (int k = 0; k < 2; ++k)
    EXPECT_LT((merged.views[k].origin.cast<double>() - (t.true_flange[k] * t.robot.hand_eye).translation()).norm(),
              0.002);
  const auto report = nlohmann::json::parse(slurp(dir() + "/merge.json"));
  EXPECT_EQ(report["frame"], "robot");
  EXPECT_EQ(report["views"].size(), 2u);

  const CliRun e =
      cli("detect-edges " + dir() + "/merged.pcd -o " + dir() + "/lines.txt --json " + dir() + "/edges.json");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.err.find("is a guess"), std::string::npos) << "every plane oriented by its own sensor: " << e.err;
  EXPECT_NE(slurp(dir() + "/lines.txt").find("# frame: robot"), std::string::npos) << "merge's output is in the base";
  const auto lines = nlohmann::json::parse(slurp(dir() + "/edges.json"))["lines"];
  for (const auto& edge : t.scene.edges) {
    if (!edge.seam) continue;
    const Eigen::Vector3d a = t.robot.base_from_world * edge.p0, b = t.robot.base_from_world * edge.p1;
    const Eigen::Vector3d d = (b - a).normalized(), mid = 0.5 * (a + b);
    double bestMm = 1e9, bestDeg = 90;
    for (const auto& l : lines) {
      if (!l["concave"].get<bool>()) continue;
      const Eigen::Vector3d p0(l["p0"][0], l["p0"][1], l["p0"][2]), p1(l["p1"][0], l["p1"][1], l["p1"][2]);
      const Eigen::Vector3d dl = (p1 - p0).normalized(), q = mid - p0;
      const double mm = (q - q.dot(dl) * dl).norm() * 1000;
      if (mm < bestMm) {
        bestMm = mm;
        bestDeg = std::acos(std::min(1.0, std::abs(d.dot(dl)))) * 180 / M_PI;
      }
    }
    std::printf("fillet: %.3f mm, %.3f deg\n", bestMm, bestDeg);
    EXPECT_LT(bestMm, 1.0);
    EXPECT_LT(bestDeg, 1.0);
  }
}

// --refine: a view of the inside corner whose flange pose is 5 mm and 1 deg off
// comes back; the report gives its correction and the overlap residual.
TEST(CliMerge, RefineReportsTheCorrectionAndBringsTheViewBack) {
  const seamline::testing::TwoSided t = seamline::testing::twoViews("corner", -30, 30, 6);
  write(
      dir() + "/truth.yaml", "kind: eye_in_hand\nrotation:\n" + [&] {
        std::string rows;
        for (int r = 0; r < 3; ++r) {
          char buf[128];
          const Eigen::Matrix3d& R = t.robot.hand_eye.linear();
          std::snprintf(buf, sizeof buf, "  - [%.12f, %.12f, %.12f]\n", R(r, 0), R(r, 1), R(r, 2));
          rows += buf;
        }
        const Eigen::Vector3d& v = t.robot.hand_eye.translation();
        char buf[128];
        std::snprintf(buf, sizeof buf, "translation: [%.12f, %.12f, %.12f]\n", v.x(), v.y(), v.z());
        return rows + buf;
      }());
  std::vector<Eigen::Isometry3d> flange = t.noisy_flange;
  const Eigen::Isometry3d& W = t.robot.base_from_world;
  flange[1] = seamline::testing::misplacement(W * Eigen::Vector3d(0, 0, 0.03), 5.0, 1.0,
                                              W.linear() * Eigen::Vector3d(0.3, -0.5, 0.8),
                                              W.linear() * Eigen::Vector3d(1, 1, -0.5)) *
              flange[1];
  const std::string clouds = writeCaptures(t, flange);
  const CliRun m = cli("merge " + clouds + "--flange-poses " + dir() + "/flange.csv --hand-eye " + dir() +
                       "/truth.yaml -o " + dir() + "/merged.pcd --refine --json " + dir() + "/merge.json");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("correction"), std::string::npos) << m.out;
  const auto j = nlohmann::json::parse(slurp(dir() + "/merge.json"));
  const auto& r = j["views"][1]["refinement"];
  EXPECT_TRUE(r["refined"].get<bool>());
  EXPECT_GT(r["translation"].get<double>(), 0.003);
  EXPECT_NEAR(r["rotation_deg"].get<double>(), 1.0, 0.15);
  EXPECT_EQ(r["constrained_directions"], 6);
  EXPECT_LT(j["overlap_rms_after"].get<double>(), j["overlap_rms_before"].get<double>());
  // The camera of view 2 back where it was (a residual turn about the part moves
  // the camera, 0.75 m away, more than the part).
  const seamline::PointCloud merged = seamline::loadCloud(dir() + "/merged.pcd");
  ASSERT_EQ(merged.views.size(), 2u);
  const Eigen::Isometry3d view1Error =
      (t.noisy_flange[0] * t.robot.hand_eye) * (t.true_flange[0] * t.robot.hand_eye).inverse();
  const Eigen::Vector3d belongs = (view1Error * t.true_flange[1] * t.robot.hand_eye).translation();
  EXPECT_LT((merged.views[1].origin.cast<double>() - belongs).norm(), 0.002);
}

}  // namespace

namespace {

// A cloud in the robot base (merge's mark): the colour seam's path says frame: robot.
TEST(CliMerge, AColourSeamOfACloudInTheBaseIsInTheRobotFrame) {
  const CliRun g =
      cli("generate usweep --sensor d435 --distance 0.3 --elevation 70 --marker green -o " + dir() + "/u.pcd");
  ASSERT_EQ(g.code, 0) << g.err;
  seamline::PointCloud c = seamline::loadCloud(dir() + "/u.pcd");
  c.robot_frame = true;
  seamline::saveCloudPcd(c, dir() + "/u-base.pcd");
  const CliRun e = cli("extract-seam " + dir() + "/u-base.pcd --hue 30:50 --sat 80:255 -o " + dir() + "/u-path.txt");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(slurp(dir() + "/u-path.txt").find("# frame: robot"), std::string::npos);
}

}  // namespace
