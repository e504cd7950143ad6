// The poses file and the robot programs: written atomically, parsed back by the
// tests' own small readers (tests/support/program_readers.h) and compared with
// the poses file: numbers, units (RAPID mm, URScript m), order of moves.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "poses/poses_file.h"
#include "poses/robot_programs.h"
#include "poses/rotations.h"
#include "support/program_readers.h"

namespace {

using namespace seamline;
using V = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/seamline-poses-" + std::to_string(getpid()) + "-" + name;
}

double quaternionDistance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// Two seams: a T-joint line with both angles (a general orientation) and two
// flat paths whose frames are exact half-turns (the rotation vector's hard case).
poses::PoseSet samplePoses() {
  LinesFile lines;
  lines.frame = "robot";
  LineRecord l;
  l.p0 = V(0.4, -0.2, 0.1);
  l.p1 = V(0.6, -0.1, 0.1);
  l.has_extra = true;
  l.id = 2;
  l.normal0 = V(0, 0, 1);
  l.normal1 = V(-1, 2, 0).normalized();
  l.concave = true;
  lines.lines.push_back(l);
  poses::PoseOptions o;
  o.work_angle_deg = 8;
  o.travel_angle_deg = 12;
  o.step = 0.03;
  poses::PoseSet set = poses::posesForLines(lines, o);
  std::vector<OrientedPoint> plusX, minusY;
  for (int i = 0; i <= 4; ++i) {
    plusX.push_back({V(0.5 + 0.02 * i, 0.1, 0.05), V(1, 0, 0), V(0, 0, 1)});
    minusY.push_back({V(0.3, 0.2 - 0.02 * i, 0.05), V(0, -1, 0), V(0, 0, 1)});
  }
  poses::PoseOptions flat;
  flat.step = 0.02;
  const poses::PoseSet paths = poses::posesForPaths({{5, plusX}, {9, minusY}}, "robot", flat);
  set.seams.insert(set.seams.end(), paths.seams.begin(), paths.seams.end());
  set.source = "sample";
  return set;
}

struct Written {
  poses::PoseSet poses;  // read back from the poses file
  std::string rapid, urscript, csv;
};

Written writeAll(const poses::PoseSet& set, const poses::ProgramOptions& options = {}) {
  const std::string base = tempPath("all");
  poses::writePosesFile(set, base + ".poses");
  poses::writeRapidModule(set, options, base + ".mod");
  poses::writeUrScript(set, options, base + ".script");
  poses::writePosesCsv(set, base + ".csv");
  return {poses::readPosesFile(base + ".poses"), slurp(base + ".mod"), slurp(base + ".script"), slurp(base + ".csv")};
}

TEST(PosesFile, RoundTripWithinTheWrittenDigits) {
  const poses::PoseSet set = samplePoses();
  const poses::PoseSet back = poses::parsePosesFile(poses::formatPosesFile(set), "mem");
  EXPECT_EQ(back.frame, "robot");
  EXPECT_EQ(back.source, "sample");
  ASSERT_EQ(back.seams.size(), set.seams.size());
  for (std::size_t s = 0; s < set.seams.size(); ++s) {
    EXPECT_EQ(back.seams[s].id, set.seams[s].id);
    ASSERT_EQ(back.seams[s].poses.size(), set.seams[s].poses.size());
    EXPECT_NEAR(back.seams[s].length, set.seams[s].length, 1e-5);
    for (std::size_t i = 0; i < set.seams[s].poses.size(); ++i) {
      const auto &a = set.seams[s].poses[i], &b = back.seams[s].poses[i];
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_LT((a.position - b.position).cwiseAbs().maxCoeff(), 0.51e-6);
      EXPECT_LT(quaternionDistance(wxyz(a.orientation), wxyz(b.orientation)), 1e-8);
    }
  }
  const std::string text = poses::formatPosesFile(set);
  EXPECT_EQ(text.rfind("# seamline poses v1\n# frame: robot\n", 0), 0u);
  EXPECT_NE(text.find("# columns: seam x y z qw qx qy qz kind\n"), std::string::npos);
  EXPECT_NE(text.find("# work_angle_deg: 8 travel_angle_deg: 12 step: 0.03 standoff: 0.05\n"), std::string::npos);
}

TEST(PosesFile, ReaderErrorsNameTheLine) {
  const std::string head = "# seamline poses v1\n# frame: robot\n";
  const std::string row = "0 0.1 0.2 0.3 1 0 0 0 weld\n";
  auto expectError = [](const std::string& text, const std::string& words) {
    try {
      poses::parsePosesFile(text, "p.txt");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError("", "empty");
  expectError("# seamline lines v1\n" + row, "not a seamline poses v1 file");
  expectError(head + "0 0.1 0.2 0.3 1 0 0 0\n", "line 3: a poses row needs 9 fields");
  expectError(head + "0 0.1 0.2 0.3 1 0 0 0 weave\n", "kind must be approach, weld or retreat");
  expectError(head + "0 0.1 0.2 nan 1 0 0 0 weld\n", "'nan' is not a number");
  expectError(head + "0 0.1 0.2 0.3 0.5 0 0 0 weld\n", "not of unit length");
  expectError(head + "0.5 0.1 0.2 0.3 1 0 0 0 weld\n", "whole number");
  expectError(head + row + "1 0.1 0.2 0.3 1 0 0 0 weld\n" + row, "line 5: the rows of seam 0 are not consecutive");
  EXPECT_EQ(poses::parsePosesFile(head + row + row, "p.txt").seams.size(), 1u);
}

TEST(RobotPrograms, RapidTargetsInMillimetresInPoseOrder) {
  const poses::PoseSet set = samplePoses();
  const Written w = writeAll(set);
  const seamline::testing::RapidModule m = seamline::testing::parseRapidModule(w.rapid);
  EXPECT_EQ(m.name, "SeamlineWeld");
  std::size_t total = 0;
  for (const auto& s : w.poses.seams) total += s.poses.size();
  EXPECT_EQ(m.targets.size(), total);
  // main: configuration monitoring off (the placeholder confdata), then one call per seam in order.
  EXPECT_EQ(m.main_other, (std::vector<std::string>{"ConfJ\\Off;", "ConfL\\Off;"}));
  ASSERT_EQ(m.main_calls.size(), w.poses.seams.size());
  for (std::size_t s = 0; s < w.poses.seams.size(); ++s) {
    const poses::SeamPoses& seam = w.poses.seams[s];
    const std::string proc = "Seam" + std::to_string(seam.id);
    EXPECT_EQ(m.main_calls[s], proc);
    ASSERT_TRUE(m.procs.count(proc)) << proc;
    const auto& moves = m.procs.at(proc);
    ASSERT_EQ(moves.size(), seam.poses.size()) << proc;
    for (std::size_t i = 0; i < moves.size(); ++i) {
      const poses::Pose& p = seam.poses[i];
      const seamline::testing::RapidMove& mv = moves[i];
      const bool firstWeld = i == 1, lastWeld = i + 2 == moves.size();
      EXPECT_EQ(mv.instruction, i == 0 ? "MoveJ" : "MoveL") << proc << " " << i;
      EXPECT_EQ(mv.speed, i == 0                                              ? "vSeamlineAir"
                          : (firstWeld || p.kind == poses::PoseKind::retreat) ? "vSeamlineApproach"
                                                                              : "vSeamlineWeld")
          << proc << " " << i;
      EXPECT_EQ(mv.zone, (p.kind == poses::PoseKind::weld && !firstWeld && !lastWeld) ? "zSeamline" : "fine");
      EXPECT_EQ(mv.tool, "tWeldGun");
      EXPECT_EQ(mv.wobj, "wobj0");
      EXPECT_EQ(mv.arc_on_after, firstWeld) << proc << " " << i;
      EXPECT_EQ(mv.arc_off_after, lastWeld) << proc << " " << i;
      ASSERT_TRUE(m.targets.count(mv.target)) << mv.target;
      const seamline::testing::RapidTarget& t = m.targets.at(mv.target);
      // mm in RAPID, m in the poses file (6 decimals): 1 um each way.
      EXPECT_LT((t.trans_mm - 1000.0 * p.position).cwiseAbs().maxCoeff(), 1.01e-3) << mv.target;
      EXPECT_LT(quaternionDistance(t.quaternion, wxyz(p.orientation)), 2e-8) << mv.target;
      EXPECT_NEAR(t.quaternion.norm(), 1.0, 1e-7);
      EXPECT_EQ(t.confdata, "[0,0,0,0]");
      EXPECT_EQ(t.extax, "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]");
    }
  }
  EXPECT_EQ(m.constants.at("vSeamlineWeld"), "[10,500,5000,1000]");
  EXPECT_EQ(m.constants.at("vSeamlineApproach"), "[50,500,5000,1000]");
  EXPECT_EQ(m.constants.at("zSeamline"), "[FALSE,1,1,1,0.1,1,0.1]");
  for (const char* words : {"confdata [0,0,0,0]", "9E+09", "ARC ON", "ArcLStart", "TCP", "Frame: robot"})
    EXPECT_NE(w.rapid.find(words), std::string::npos) << words;
}

TEST(RobotPrograms, RapidOptions) {
  poses::ProgramOptions o;
  o.name = "Cell3";
  o.tool = "tBinzel";
  o.wobj = "wPart";
  o.weld_speed = 0.008;
  o.blend = 0;
  const seamline::testing::RapidModule m =
      seamline::testing::parseRapidModule(poses::formatRapidModule(samplePoses(), o));
  EXPECT_EQ(m.name, "Cell3");
  EXPECT_EQ(m.constants.at("vSeamlineWeld"), "[8,500,5000,1000]");
  EXPECT_FALSE(m.constants.count("zSeamline")) << "no blending: every target is fine";
  for (const auto& [proc, moves] : m.procs)
    for (const auto& mv : moves) {
      EXPECT_EQ(mv.zone, "fine");
      EXPECT_EQ(mv.tool, "tBinzel");
      EXPECT_EQ(mv.wobj, "wPart");
    }
}

TEST(RobotPrograms, UrScriptPosesInMetresWithRotationVectors) {
  const poses::PoseSet set = samplePoses();
  const Written w = writeAll(set);
  const seamline::testing::UrProgram u = seamline::testing::parseUrScript(w.urscript);
  EXPECT_TRUE(u.layout_ok) << "URControl needs def/end in column 1 and every other line indented";
  EXPECT_EQ(u.name, "SeamlineWeld");
  EXPECT_EQ(u.variables.at("weld_v"), 0.01);
  EXPECT_EQ(u.variables.at("approach_v"), 0.05);
  EXPECT_EQ(u.variables.at("linear_a"), 0.5);
  EXPECT_EQ(u.variables.at("joint_v"), 1.0);
  EXPECT_EQ(u.variables.at("joint_a"), 1.4);
  std::size_t k = 0;
  for (const poses::SeamPoses& seam : w.poses.seams) {
    for (std::size_t i = 0; i < seam.poses.size(); ++i, ++k) {
      ASSERT_LT(k, u.moves.size());
      const seamline::testing::UrMove& mv = u.moves[k];
      const poses::Pose& p = seam.poses[i];
      const bool firstWeld = i == 1, lastWeld = i + 2 == seam.poses.size();
      EXPECT_EQ(mv.seam, seam.id);
      EXPECT_EQ(mv.instruction, i == 0 ? "movej" : "movel");
      EXPECT_EQ(mv.a, i == 0 ? "joint_a" : "linear_a");
      EXPECT_EQ(mv.v, i == 0 ? "joint_v" : (firstWeld || i + 1 == seam.poses.size()) ? "approach_v" : "weld_v");
      EXPECT_EQ(mv.arc_on_after, firstWeld);
      EXPECT_EQ(mv.arc_off_after, lastWeld);
      // Metres in both files, 6 decimals each.
      EXPECT_LT((mv.position - p.position).cwiseAbs().maxCoeff(), 1.01e-6);
      // The rotation vector, turned back into a rotation by the test's own
      // formula, is the pose's orientation; it is the short way round (<= pi).
      const V& r = mv.rotation_vector;
      EXPECT_LE(r.norm(), kPi + 1e-6);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(r.norm(), r.normalized()));
      EXPECT_LT(quaternionDistance(wxyz(q), wxyz(p.orientation)), 2e-6) << seam.id << " " << i;
      const bool blended = p.kind == poses::PoseKind::weld && !firstWeld && !lastWeld;
      if (blended) {
        EXPECT_GT(mv.r, 0);
        EXPECT_LE(mv.r, 0.001);
        EXPECT_LE(mv.r, 0.4 * (p.position - seam.poses[i - 1].position).norm() + 1e-9);
      } else {
        EXPECT_EQ(mv.r, 0) << "no blend where the robot must stop: " << seam.id << " " << i;
      }
    }
  }
  EXPECT_EQ(k, u.moves.size());
  // The flat seams are exact half-turns; their rotation vectors have length pi.
  EXPECT_NEAR(u.moves[w.poses.seams[0].poses.size() + 1].rotation_vector.norm(), kPi, 1e-5);
}

TEST(RobotPrograms, CsvHasEveryPoseWithConsistentOrientations) {
  const poses::PoseSet set = samplePoses();
  const Written w = writeAll(set);
  std::istringstream in(w.csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "seam,index,kind,frame,x,y,z,qw,qx,qy,qz,rx,ry,rz,a_deg,b_deg,c_deg");
  std::size_t rows = 0;
  for (const poses::SeamPoses& seam : w.poses.seams) {
    for (std::size_t i = 0; i < seam.poses.size(); ++i, ++rows) {
      ASSERT_TRUE(std::getline(in, line));
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
      ASSERT_EQ(f.size(), 17u) << line;
      const poses::Pose& p = seam.poses[i];
      EXPECT_EQ(std::stoi(f[0]), seam.id);
      EXPECT_EQ(std::stoul(f[1]), i);
      EXPECT_EQ(f[2], poses::poseKindName(p.kind));
      EXPECT_EQ(f[3], "robot");
      const V pos(std::stod(f[4]), std::stod(f[5]), std::stod(f[6]));
      EXPECT_LT((pos - p.position).cwiseAbs().maxCoeff(), 1.01e-6);
      const Eigen::Vector4d q(std::stod(f[7]), std::stod(f[8]), std::stod(f[9]), std::stod(f[10]));
      EXPECT_LT(quaternionDistance(q, wxyz(p.orientation)), 2e-8);
      const V r(std::stod(f[11]), std::stod(f[12]), std::stod(f[13]));
      EXPECT_LT((Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix() - p.frame()).norm(), 1e-7);
      const V abc = V(std::stod(f[14]), std::stod(f[15]), std::stod(f[16])) * (kPi / 180);
      const Eigen::Matrix3d e = (Eigen::AngleAxisd(abc.x(), V::UnitZ()) * Eigen::AngleAxisd(abc.y(), V::UnitY()) *
                                 Eigen::AngleAxisd(abc.z(), V::UnitX()))
                                    .toRotationMatrix();
      EXPECT_LT((e - p.frame()).norm(), 1e-6);
    }
  }
  EXPECT_FALSE(std::getline(in, line)) << "no rows beyond the poses";
}

TEST(RobotPrograms, BadOptionsAreErrorsAndLeaveTheOldFile) {
  const std::string path = tempPath("keep.mod");
  std::ofstream(path) << "precious\n";
  for (auto change : std::vector<void (*)(poses::ProgramOptions&)>{
           [](poses::ProgramOptions& o) { o.tool = "weld-gun"; }, [](poses::ProgramOptions& o) { o.name = "1st"; },
           [](poses::ProgramOptions& o) { o.wobj = ""; },
           [](poses::ProgramOptions& o) { o.name = std::string(33, 'a'); },
           [](poses::ProgramOptions& o) { o.weld_speed = 0; }, [](poses::ProgramOptions& o) { o.joint_speed = NAN; },
           [](poses::ProgramOptions& o) { o.blend = -0.001; }}) {
    poses::ProgramOptions o;
    change(o);
    EXPECT_THROW(poses::writeRapidModule(samplePoses(), o, path), Error);
    EXPECT_THROW(poses::writeUrScript(samplePoses(), o, path), Error);
  }
  EXPECT_EQ(slurp(path), "precious\n");
  EXPECT_THROW(poses::writePosesFile(samplePoses(), "/no/such/folder/x.poses"), Error);
  EXPECT_EQ(poses::programFormatFromName("rapid"), poses::ProgramFormat::rapid);
  EXPECT_EQ(poses::programFormatFromName("urscript"), poses::ProgramFormat::urscript);
  EXPECT_EQ(poses::programFormatFromName("csv"), poses::ProgramFormat::csv);
  EXPECT_EQ(poses::programFormatFromName("poses"), poses::ProgramFormat::poses);
  EXPECT_FALSE(poses::programFormatFromName("krl"));
}

TEST(RobotPrograms, SensorFrameProgramsSayThatTheyAreNotInRobotCoordinates) {
  poses::PoseSet set = samplePoses();
  set.frame = "sensor";
  for (const std::string& text : {poses::formatRapidModule(set, {}), poses::formatUrScript(set, {})})
    EXPECT_NE(text.find("NOT robot coordinates"), std::string::npos);
}

}  // namespace
