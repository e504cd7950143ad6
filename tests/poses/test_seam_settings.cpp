// Weld settings per seam (issue 24): the retreat standoff, the reverse
// direction, settings per line against the one-options form, the headers that
// name a seam's own settings, and the format of an output file's extension.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "poses/poses_file.h"
#include "poses/program_files.h"
#include "poses/robot_programs.h"
#include "poses/torch_poses.h"

namespace {

using namespace seamline;
using V = Eigen::Vector3d;

// A T joint along +x: faces +z and -y.
LinesFile tjoint() {
  LinesFile f;
  for (int id = 0; id < 2; ++id) {
    LineRecord l;
    l.p0 = V(0, 0.1 * id, 0.8);
    l.p1 = V(0.2, 0.1 * id, 0.8);
    l.has_extra = true;
    l.id = id;
    l.normal0 = V(0, 0, 1);
    l.normal1 = V(0, -1, 0);
    l.concave = true;
    f.lines.push_back(l);
  }
  return f;
}

TEST(SeamSettings, RetreatStandoffIsItsOwnDistanceAndZeroMeansTheApproach) {
  poses::PoseOptions o;
  o.standoff = 0.04;
  o.retreat_standoff = 0.09;
  const poses::PoseSet set = poses::posesForLines(tjoint(), o);
  const auto& p = set.seams[0].poses;
  EXPECT_NEAR((p.front().position - p[1].position).norm(), 0.04, 1e-12);
  EXPECT_NEAR((p.back().position - p[p.size() - 2].position).norm(), 0.09, 1e-12);
  o.retreat_standoff = 0;
  const poses::PoseSet set2 = poses::posesForLines(tjoint(), o);
  const auto& q = set2.seams[0].poses;
  EXPECT_NEAR((q.back().position - q[q.size() - 2].position).norm(), 0.04, 1e-12);
  o.retreat_standoff = -0.01;
  EXPECT_THROW(poses::validatePoseOptions(o), Error);
}

TEST(SeamSettings, PerLineSettingsEqualTheOneOptionsFormWhenAllAreTheDefaults) {
  poses::PoseOptions o;
  o.work_angle_deg = 15;
  o.step = 0.03;
  const LinesFile f = tjoint();
  const poses::PoseSet one = poses::posesForLines(f, o);
  const poses::PoseSet per = poses::posesForLines(f, {{o, false}, {o, false}}, o);
  EXPECT_EQ(poses::formatPosesFile(one), poses::formatPosesFile(per));
  EXPECT_EQ(poses::formatRapidModule(one, {}), poses::formatRapidModule(per, {}));
  EXPECT_THROW(poses::posesForLines(f, {{o, false}}, o), Error);  // one setting for two lines
}

TEST(SeamSettings, ReverseWeldsFromTheEndAndKeepsTheTiltTowardPlaneZero) {
  poses::PoseOptions o;
  o.work_angle_deg = 20;
  const LinesFile f = tjoint();
  const poses::PoseSet set = poses::posesForLines(f, {{o, false}, {o, true}}, o);
  const auto& fwd = set.seams[0].poses;
  const auto& rev = set.seams[1].poses;
  EXPECT_LT((rev[1].position - f.lines[1].p1).norm(), 1e-12);
  EXPECT_LT((rev[rev.size() - 2].position - f.lines[1].p0).norm(), 1e-12);
  const Eigen::Matrix3d a = fwd[1].frame(), b = rev[1].frame();
  EXPECT_NEAR(a.col(0).dot(b.col(0)), -1, 1e-12);  // travel the other way
  EXPECT_NEAR(a.col(2).dot(b.col(2)), 1, 1e-12);   // the same torch axis: still toward plane 0
}

TEST(SeamSettings, HeadersNameTheSeamsWithTheirOwnSettings) {
  poses::PoseOptions o, own;
  own.travel_angle_deg = -10;
  own.retreat_standoff = 0.08;
  const poses::PoseSet set = poses::posesForLines(tjoint(), {{o, false}, {own, true}}, o);
  const std::string file = poses::formatPosesFile(set);
  EXPECT_NE(file.find("# seam 1: work_angle_deg: 0 travel_angle_deg: -10 step: 0.01 standoff: 0.05 "
                      "retreat_standoff: 0.08 reverse: true\n"),
            std::string::npos)
      << file;
  EXPECT_EQ(file.find("# seam 0:"), std::string::npos);
  const std::string rapid = poses::formatRapidModule(set, {});
  EXPECT_NE(rapid.find("! Seam 1: work angle 0 deg, travel angle -10 deg, step 10 mm, standoff 50 mm (retreat 80 "
                       "mm), reversed"),
            std::string::npos)
      << rapid;
}

TEST(SeamSettings, FormatFromTheExtension) {
  EXPECT_EQ(poses::programFormatFromExtension("/a/b/weld.mod"), poses::ProgramFormat::rapid);
  EXPECT_EQ(poses::programFormatFromExtension("weld.SCRIPT"), poses::ProgramFormat::urscript);
  EXPECT_EQ(poses::programFormatFromExtension("weld.csv"), poses::ProgramFormat::csv);
  EXPECT_EQ(poses::programFormatFromExtension("weld.txt"), poses::ProgramFormat::poses);
  EXPECT_FALSE(poses::programFormatFromExtension("weld.prg"));
  EXPECT_FALSE(poses::programFormatFromExtension("/a.mod/weld"));
  EXPECT_FALSE(poses::programFormatFromExtension("weld"));
}

}  // namespace
