// seamline-cli poses run as a process (issue 12): a simulated T joint through
// generate and detect-edges against the scene's true seam and planes, the robot
// programs against the poses file, calibration, paths, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "calib/calibration_file.h"
#include "cli_run.h"
#include "core/lines_file.h"
#include "poses/poses_file.h"
#include "sim/scenes.h"
#include "sim/simulator.h"
#include "support/program_readers.h"

namespace {

using namespace seamline;
using e2e::slurp;
using e2e::write;
using V = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

std::string dir() { return e2e::dir("seamline-e2e-poses-"); }
e2e::CliRun cli(const std::string& args) { return e2e::runCli(dir(), args); }

double angleDeg(const V& a, const V& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg; }

// The scene's weld seams in the sensor frame, as generate places the camera.
struct TrueSeam {
  V p0, p1, n0, n1, u0, u1;
};

std::vector<TrueSeam> trueSeams() {
  SimParams p;  // the flags of SetUpTestSuite: defaults and --seed 3
  p.seed = 3;
  const sim::Scene scene = sim::makeScene("tjoint", p.table);
  const sim::Camera cam = sim::makeCamera(p, scene);
  const Eigen::Matrix3d toSensor = cam.world_from_camera.transpose();
  std::vector<TrueSeam> out;
  for (const sim::TrueEdge& e : scene.edges)
    if (e.seam)
      out.push_back(
          {cam.toCamera(e.p0), cam.toCamera(e.p1), toSensor * e.n0, toSensor * e.n1, toSensor * e.u0, toSensor * e.u1});
  return out;
}

double distanceToLine(const V& q, const V& a, const V& b) {
  const V d = (b - a).normalized();
  return (q - a - (q - a).dot(d) * d).norm();
}

// The true seam the weld poses of `seam` lie on (within 3 mm), or nullptr.
const TrueSeam* matchSeam(const poses::SeamPoses& seam, const std::vector<TrueSeam>& truth) {
  for (const TrueSeam& t : truth) {
    bool all = true;
    for (const auto& p : seam.poses)
      if (p.kind == poses::PoseKind::weld && distanceToLine(p.position, t.p0, t.p1) > 0.003) all = false;
    if (all) return &t;
  }
  return nullptr;
}

V bodyInSection(const Eigen::Matrix3d& frame, const V& seam) {
  V body = -frame.col(2);
  body -= body.dot(seam) * seam;
  return body.normalized();
}

double quaternionDistance(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return std::min((a - b).norm(), (a + b).norm());
}

Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

class CliPoses : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const e2e::CliRun g = cli("generate tjoint -o " + dir() + "/tj.pcd --truth " + dir() + "/tj.truth --seed 3");
    ASSERT_EQ(g.code, 0) << g.err;
    const e2e::CliRun d = cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/tj.lines");
    ASSERT_EQ(d.code, 0) << d.err;
  }
  std::string guardedOutput() {
    const std::string path = dir() + "/keep.out";
    write(path, "precious\n");
    return path;
  }
};

TEST_F(CliPoses, SimulatedTJointPosesFollowTheTrueSeamAndPlanes) {
  const e2e::CliRun r = cli("poses " + dir() + "/tj.lines -o " + dir() + "/tj.poses");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  const poses::PoseSet set = poses::readPosesFile(dir() + "/tj.poses");
  EXPECT_EQ(set.frame, "sensor");
  const std::vector<TrueSeam> truth = trueSeams();
  int matched = 0;
  for (const poses::SeamPoses& seam : set.seams) {
    const TrueSeam* t = matchSeam(seam, truth);
    if (!t) continue;
    ++matched;
    const V along = (t->p1 - t->p0).normalized();
    const V bisector = -(t->n0 + t->n1).normalized();
    ASSERT_GE(seam.poses.size(), 4u);
    for (std::size_t i = 1; i + 1 < seam.poses.size(); ++i) {
      const Eigen::Matrix3d R = seam.poses[i].frame();
      // Detected planes carry the sensor's noise: about a degree, not the 0.01 of exact normals.
      EXPECT_LT(angleDeg(R.col(2), bisector), 1.5) << i;
      EXPECT_LT(std::min(angleDeg(R.col(0), along), angleDeg(R.col(0), -along)), 1.5) << i;
      if (i > 1) {
        EXPECT_LE((seam.poses[i].position - seam.poses[i - 1].position).norm(), 0.010 + 1e-6) << "step 10 mm";
      }
    }
    const auto& approach = seam.poses.front();
    EXPECT_EQ(approach.kind, poses::PoseKind::approach);
    EXPECT_NEAR((approach.position - seam.poses[1].position).norm(), 0.050, 2e-6);
    // The approach is out in the free space of both plates.
    EXPECT_GT((approach.position - seam.poses[1].position).dot(t->n0), 0.03);
    EXPECT_GT((approach.position - seam.poses[1].position).dot(t->n1), 0.03);
  }
  EXPECT_EQ(matched, 1) << "the T joint's visible fillet";
}

TEST_F(CliPoses, WorkAndTravelAnglesOnTheSimulatedTJoint) {
  const e2e::CliRun r = cli("poses " + dir() + "/tj.lines -o " + dir() + "/wt.poses --work-angle 10 --travel-angle 15");
  ASSERT_EQ(r.code, 0) << r.err;
  const poses::PoseSet set = poses::readPosesFile(dir() + "/wt.poses");
  const LinesFile lines = readLinesFile(dir() + "/tj.lines");
  const std::vector<TrueSeam> truth = trueSeams();
  ASSERT_EQ(set.seams.size(), lines.lines.size());
  int matched = 0;
  for (std::size_t s = 0; s < set.seams.size(); ++s) {
    const TrueSeam* t = matchSeam(set.seams[s], truth);
    if (!t) continue;
    ++matched;
    // Which true plate is the file's plane 0: the one whose normal it matches.
    const LineRecord& l = lines.lines[s];
    const bool n0IsTrue0 = l.normal0.dot(t->n0) > l.normal0.dot(t->n1);
    const V u0 = n0IsTrue0 ? t->u0 : t->u1, u1 = n0IsTrue0 ? t->u1 : t->u0;
    const V travel = (l.p1 - l.p0).normalized();
    const Eigen::Matrix3d R = set.seams[s].poses[1].frame();
    // 90 deg joint: the torch sits 45 - 10 deg from plate 0 and 45 + 10 from plate 1 ...
    EXPECT_NEAR(angleDeg(bodyInSection(R, travel), u0), 35, 1.5);
    EXPECT_NEAR(angleDeg(bodyInSection(R, travel), u1), 55, 1.5);
    // ... and leans 15 deg toward the travel direction (push).
    EXPECT_NEAR(std::asin(R.col(2).dot(travel)) / kDeg, 15, 1e-4);
  }
  EXPECT_EQ(matched, 1);
}

TEST_F(CliPoses, ProgramsAgreeWithThePosesFile) {
  const std::string common = " --work-angle -5 --travel-angle 10 --step 0.02 --standoff 0.04";
  for (const char* f : {"poses", "rapid", "urscript", "csv"}) {
    const e2e::CliRun r = cli("poses " + dir() + "/tj.lines -o " + dir() + "/p." + f + " --format " + f + common);
    ASSERT_EQ(r.code, 0) << f << ": " << r.err;
    if (std::string(f) == "rapid" || std::string(f) == "urscript") {
      EXPECT_NE(r.err.find("not the robot's"), std::string::npos) << "sensor-frame program warned about";
    }
  }
  const poses::PoseSet set = poses::readPosesFile(dir() + "/p.poses");
  const auto rapid = seamline::testing::parseRapidModule(slurp(dir() + "/p.rapid"));
  const auto ur = seamline::testing::parseUrScript(slurp(dir() + "/p.urscript"));
  EXPECT_TRUE(ur.layout_ok);
  std::size_t k = 0;
  for (const poses::SeamPoses& seam : set.seams) {
    const auto& moves = rapid.procs.at("Seam" + std::to_string(seam.id));
    ASSERT_EQ(moves.size(), seam.poses.size());
    for (std::size_t i = 0; i < seam.poses.size(); ++i, ++k) {
      const poses::Pose& p = seam.poses[i];
      const auto& t = rapid.targets.at(moves[i].target);
      EXPECT_LT((t.trans_mm - 1000 * p.position).cwiseAbs().maxCoeff(), 1.01e-3) << "RAPID in mm";
      EXPECT_LT(quaternionDistance(t.quaternion, wxyz(p.orientation)), 2e-8);
      EXPECT_EQ(moves[i].instruction, i == 0 ? "MoveJ" : "MoveL");
      ASSERT_LT(k, ur.moves.size());
      const auto& u = ur.moves[k];
      EXPECT_LT((u.position - p.position).cwiseAbs().maxCoeff(), 1.01e-6) << "URScript in m";
      const V& rv = u.rotation_vector;
      EXPECT_LT(quaternionDistance(wxyz(Eigen::Quaterniond(Eigen::AngleAxisd(rv.norm(), rv.normalized()))),
                                   wxyz(p.orientation)),
                2e-6);
      EXPECT_EQ(u.instruction, i == 0 ? "movej" : "movel");
    }
  }
  EXPECT_EQ(k, ur.moves.size());
  const std::string csv = slurp(dir() + "/p.csv");
  EXPECT_EQ(csv.rfind("seam,index,kind,frame,x,y,z,qw,qx,qy,qz,rx,ry,rz,a_deg,b_deg,c_deg\n", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), k + 1);
}

// Marks under a known transform (90 deg about z, a shift), exact.
std::string pairsCsv() {
  std::string s = "xs,ys,zs,xr,yr,zr\n";
  const double pts[6][3] = {{0.1, -0.2, 0.7},  {-0.15, 0.1, 0.8}, {0.2, 0.15, 0.65},
                            {-0.1, -0.1, 0.9}, {0.05, 0.2, 0.95}, {0.25, -0.05, 0.85}};
  for (const auto& p : pts) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", p[0], p[1], p[2], -p[1] + 0.5, p[0] - 0.2,
                  p[2] + 0.1);
    s += buf;
  }
  return s;
}

TEST_F(CliPoses, CalibrationTransformsPosesAsCalibrateSays) {
  write(dir() + "/pairs.csv", pairsCsv());
  ASSERT_EQ(cli("calibrate " + dir() + "/pairs.csv -o " + dir() + "/cal.yaml").code, 0);
  const std::string angles = " --work-angle 7 --travel-angle -4";
  ASSERT_EQ(cli("poses " + dir() + "/tj.lines -o " + dir() + "/s.poses" + angles).code, 0);
  const e2e::CliRun r =
      cli("poses " + dir() + "/tj.lines -o " + dir() + "/r.poses --calibration " + dir() + "/cal.yaml" + angles);
  ASSERT_EQ(r.code, 0) << r.err;
  const SimilarityTransform T = calib::readCalibrationFile(dir() + "/cal.yaml").transform;
  const poses::PoseSet s = poses::readPosesFile(dir() + "/s.poses"), rb = poses::readPosesFile(dir() + "/r.poses");
  EXPECT_EQ(rb.frame, "robot");
  ASSERT_EQ(s.seams.size(), rb.seams.size());
  for (std::size_t i = 0; i < s.seams.size(); ++i) {
    ASSERT_EQ(s.seams[i].poses.size(), rb.seams[i].poses.size());
    for (std::size_t k = 0; k < s.seams[i].poses.size(); ++k) {
      const auto &a = s.seams[i].poses[k], &b = rb.seams[i].poses[k];
      EXPECT_LT((b.position - T.apply(a.position)).norm(), 3e-6) << "positions by apply";
      EXPECT_LT((b.frame() - T.rotation * a.frame()).norm(), 1e-7) << "orientations by the rotation";
    }
  }
  // Lines already in the robot frame are not mapped a second time.
  ASSERT_EQ(
      cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/robot.lines --calibration " + dir() + "/cal.yaml").code,
      0);
  const std::string out = guardedOutput();
  const e2e::CliRun twice = cli("poses " + dir() + "/robot.lines -o " + out + " --calibration " + dir() + "/cal.yaml");
  EXPECT_EQ(twice.code, 1);
  EXPECT_NE(twice.err.find("already in the robot frame"), std::string::npos) << twice.err;
  const e2e::CliRun once = cli("poses " + dir() + "/robot.lines -o " + dir() + "/r2.poses --format rapid");
  EXPECT_EQ(once.code, 0) << once.err;
  EXPECT_EQ(once.err.find("not the robot's"), std::string::npos) << "a robot-frame program is not warned about";
  EXPECT_EQ(slurp(out), "precious\n");
}

TEST_F(CliPoses, PathAndPathsFiles) {
  ASSERT_EQ(
      cli("generate butt --sensor d435 --distance 0.3 --elevation 70 --marker blue -o " + dir() + "/butt.pcd").code, 0);
  const e2e::CliRun x =
      cli("extract-seam " + dir() + "/butt.pcd --hue 110:120 --sat 110:255 --points 60 -o " + dir() + "/butt.path");
  ASSERT_EQ(x.code, 0) << x.err;
  e2e::CliRun r = cli("poses " + dir() + "/butt.path -o " + dir() + "/butt.poses --step 0.005");
  ASSERT_EQ(r.code, 0) << r.err;
  const poses::PoseSet one = poses::readPosesFile(dir() + "/butt.poses");
  ASSERT_EQ(one.seams.size(), 1u);
  EXPECT_EQ(one.seams[0].id, 0);

  // The same rows as a paths file with two seams (ids 3 and 8): the halves of the path.
  const std::string pathText = slurp(dir() + "/butt.path");
  std::istringstream in(pathText);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  ASSERT_EQ(rows.size(), 60u);
  std::string paths = "# seamline paths v1\n# frame: sensor\n";
  for (std::size_t i = 0; i < rows.size(); ++i) paths += (i < 30 ? "3 " : "8 ") + rows[i] + "\n";
  write(dir() + "/two.paths", paths);
  r = cli("poses " + dir() + "/two.paths -o " + dir() + "/two.poses --format urscript");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ur = seamline::testing::parseUrScript(slurp(dir() + "/two.poses"));
  ASSERT_FALSE(ur.moves.empty());
  EXPECT_EQ(ur.moves.front().seam, 3);
  EXPECT_EQ(ur.moves.back().seam, 8);
  int movej = 0;
  for (const auto& m : ur.moves) movej += m.instruction == "movej";
  EXPECT_EQ(movej, 2) << "one approach per seam";

  // Each weld pose's z is the surface normal at its place on the path, reversed.
  const auto path = one.seams[0].poses;
  std::vector<std::pair<V, V>> rowsPN;
  for (const auto& row : rows) {
    std::istringstream ls(row);
    V p, t, n;
    ls >> p.x() >> p.y() >> p.z() >> t.x() >> t.y() >> t.z() >> n.x() >> n.y() >> n.z();
    rowsPN.push_back({p, n});
  }
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < rowsPN.size(); ++k)
      if ((rowsPN[k].first - path[i].position).norm() < (rowsPN[best].first - path[i].position).norm()) best = k;
    EXPECT_LT(angleDeg(path[i].frame().col(2), -rowsPN[best].second), 3.0) << i;
  }
}

struct BadPoses {
  std::string name;
  std::string contents;  // the input file; empty: see args
  std::string args;      // extra arguments
  std::string expect;    // words the message must contain
};

void PrintTo(const BadPoses& b, std::ostream* os) { *os << b.name; }

class CliPosesBadInput : public CliPoses, public ::testing::WithParamInterface<BadPoses> {};

const std::string kLinesHead = "# seamline lines v1\n# frame: sensor\n";
const std::string kGoodLine = "0 0 0 0.2 0 0 0 0 0 1 0 1 0 1 0.2\n";

TEST_P(CliPosesBadInput, ClearMessageExitOneOutputUntouched) {
  const BadPoses& b = GetParam();
  const std::string input = dir() + "/bad-" + b.name + ".txt";
  if (b.name != "missing") write(input, b.contents);
  const std::string out = guardedOutput();
  const e2e::CliRun r = cli("poses " + input + " -o " + out + " " + b.args);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "precious\n");
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliPosesBadInput,
    ::testing::Values(
        BadPoses{"missing", "", "", "cannot open"}, BadPoses{"empty", "", "", "empty"},
        BadPoses{"wrong_file", "ply\nformat ascii 1.0\n", "", "not a seamline lines, path or paths file"},
        BadPoses{"no_normals", kLinesHead + "0 0 0 0.2 0 0\n", "", "no plane normals"},
        BadPoses{"zero_length", kLinesHead + "0.1 0 0 0.1 0 0 0 0 0 1 0 1 0 1 0\n", "", "zero length"},
        BadPoses{"nan", kLinesHead + "0 0 0 nan 0 0 0 0 0 1 0 1 0 1 0.2\n", "", "not a number"},
        BadPoses{"no_lines", kLinesHead, "", "no lines"},
        BadPoses{"short_path", "# seamline path v1\n0 0 0 1 0 0 0 0 1\n", "", "at least 2"},
        BadPoses{"path_nan", "# seamline path v1\n0 0 0 1 0 0 0 0 1\nnan 0 0 1 0 0 0 0 1\n", "", "not a number"},
        BadPoses{"split_paths",
                 "# seamline paths v1\n1 0 0 0 1 0 0 0 0 1\n2 0 0 0 1 0 0 0 0 1\n1 0.1 0 0 1 0 0 0 0 1\n", "",
                 "not consecutive"},
        BadPoses{"work_angle_past_plane", kLinesHead + kGoodLine, "--work-angle 50", "past plane 0"},
        BadPoses{"bad_calibration", kLinesHead + kGoodLine, "--calibration /no/such/calib.yaml", "cannot open"}),
    [](const ::testing::TestParamInfo<BadPoses>& i) { return i.param.name; });

TEST_F(CliPoses, UsageErrorsExitTwo) {
  const std::string out = guardedOutput();
  const std::string in = dir() + "/tj.lines";
  EXPECT_EQ(cli("poses " + in).code, 2);                                    // no -o
  EXPECT_EQ(cli("poses -o " + out).code, 2);                                // no input
  EXPECT_EQ(cli("poses " + in + " " + in + " -o " + out).code, 2);          // two inputs
  EXPECT_EQ(cli("poses " + in + " -o " + out + " --format kuka").code, 2);  // unknown format
  EXPECT_EQ(cli("poses " + in + " -o " + out + " --step ten").code, 2);
  EXPECT_EQ(cli("poses " + in + " -o " + out + " --work-angle").code, 2);  // no value
  EXPECT_EQ(cli("poses " + in + " -o " + out + " --weave").code, 2);
  // Values outside the flags' ranges are mistakes in the command line too.
  for (const std::string bad : {"--step 0", "--step -0.01", "--standoff 0", "--standoff nan", "--work-angle 90",
                                "--travel-angle -90", "--step 0.01 --step 0.02"}) {
    const e2e::CliRun r = cli("poses " + in + " -o " + out + " " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << "names the flag: " << r.err;
  }
  EXPECT_EQ(slurp(out), "precious\n");
  const e2e::CliRun help = cli("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("seamline-cli poses LINES.txt|PATH.txt|PATHS.txt -o OUT [--format poses|rapid|urscript|csv]"),
            std::string::npos);
}

}  // namespace

namespace {

// --clearance (issue 24, item 7, headless): the simulator's tjointwall through
// generate and detect-edges; the fillet beside the wall is flagged with its
// clearing angles, which then give a clear torch; a cloud of another frame is
// refused and the output stays as it was.
TEST(CliPosesClearance, TheWallIsFlaggedAndTheSuggestedAnglesClearIt) {
  const std::string d = e2e::dir("seamline-e2e-clearance-");
  auto run = [&](const std::string& args) { return e2e::runCli(d, args); };
  ASSERT_EQ(run("generate tjointwall -o " + d + "/wall.pcd").code, 0);
  ASSERT_EQ(run("detect-edges " + d + "/wall.pcd -o " + d + "/lines.txt").code, 0);
  const e2e::CliRun flagged = run("poses " + d + "/lines.txt -o " + d + "/a.txt --clearance " + d + "/wall.pcd");
  ASSERT_EQ(flagged.code, 0) << flagged.err;
  const std::size_t at = flagged.err.find("clears at --work-angle ");
  ASSERT_NE(at, std::string::npos) << flagged.err;
  EXPECT_NE(flagged.err.find("warning: clearance: seam 0: nearest"), std::string::npos) << flagged.err;
  std::istringstream in(flagged.err.substr(at + 23));
  double work = 0, travel = 0;
  std::string flag;
  in >> work >> flag >> travel;
  EXPECT_EQ(flag, "--travel-angle");
  EXPECT_LT(work, 0);  // steeper, toward the web
  const e2e::CliRun clear =
      run("poses " + d + "/lines.txt -o " + d + "/b.txt --clearance " + d + "/wall.pcd --work-angle " +
          std::to_string(work) + " --travel-angle " + std::to_string(travel));
  ASSERT_EQ(clear.code, 0) << clear.err;
  EXPECT_NE(clear.err.find("clearance: seam 0: nearest"), std::string::npos) << clear.err;
  EXPECT_EQ(clear.err.find("warning: clearance: seam 0"), std::string::npos) << clear.err;
  // The seams in the sensor frame, a cloud marked as in the robot base (merge's
  // header comment): refused, nothing written.
  std::string pcd = slurp(d + "/wall.pcd");
  pcd.insert(pcd.find('\n') + 1, "# frame: robot\n");
  write(d + "/robot.pcd", pcd);
  write(d + "/a.txt", "old");
  const e2e::CliRun refused = run("poses " + d + "/lines.txt -o " + d + "/a.txt --clearance " + d + "/robot.pcd");
  EXPECT_EQ(refused.code, 1);
  EXPECT_NE(refused.err.find("is in the robot frame and the seams in the sensor frame"), std::string::npos)
      << refused.err;
  EXPECT_EQ(slurp(d + "/a.txt"), "old");
}

}  // namespace
