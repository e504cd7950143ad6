// seamline-cli run as a process: exit codes, messages, files (issue 2, bad input).
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "capture/capture_source.h"
#include "core/build_info.h"
#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/lines_file.h"
#include "e2e/cli_run.h"
#include "seam/paths_file.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

namespace {

using seamline::e2e::CliRun;
using seamline::e2e::slurp;
using seamline::e2e::write;

// ctest runs test cases as parallel processes: each gets a new folder (e2e::dir).
std::string dir() { return seamline::e2e::dir("seamline-e2e-"); }

CliRun cli(const std::string& args) { return seamline::e2e::runCli(dir(), args); }

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const CliRun g = cli("generate tjoint -o " + dir() + "/tj.pcd --truth " + dir() + "/tj.truth --seed 3");
    ASSERT_EQ(g.code, 0) << g.err;
  }
  // An existing output that a failing run must leave alone.
  std::string guardedOutput() {
    const std::string path = dir() + "/keep-lines.txt";
    write(path, "precious\n");
    return path;
  }
};

// --version (issue 14): the version of the top CMakeLists and the optional backends as
// the capture library really has them, so the line cannot claim a backend that is
// not there. From a build folder there is no installed data folder to name.
TEST(CliVersion, NamesTheVersionAndTheBackendsBuilt) {
  const CliRun r = cli("--version");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto backends = seamline::capture::availableBackends();
  auto has = [&](const char* b) { return std::find(backends.begin(), backends.end(), b) != backends.end(); };
  const std::string first = "seamline-cli " + seamline::buildInfo().version +
                            " (RealSense: " + (has("realsense") ? "yes" : "no") +
                            ", Kinect via libfreenect: " + (has("freenect") ? "yes" : "no") + ")\n";
  EXPECT_EQ(r.out.substr(0, r.out.find('\n') + 1), first) << r.out;
  EXPECT_NE(r.out.find("configuration and samples: not installed"), std::string::npos) << r.out;
  EXPECT_EQ(seamline::installedDataDir(), "");
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(Cli, DetectEdgesWritesLinesAndJsonReport) {
  const CliRun r = cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/tj.lines --json " + dir() + "/tj.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto lines = seamline::readLinesFile(dir() + "/tj.lines");
  EXPECT_EQ(lines.frame, "sensor");
  EXPECT_FALSE(lines.lines.empty());
  const auto j = nlohmann::json::parse(slurp(dir() + "/tj.json"));
  for (const char* key : {"planes", "lines", "corners", "frame", "timings_ms"}) EXPECT_TRUE(j.contains(key)) << key;
  const auto& p = j["planes"][0];
  for (const char* key : {"id", "normal", "d", "inliers", "centroid", "min", "max"})
    EXPECT_TRUE(p.contains(key)) << key;
  const auto& l = j["lines"][0];
  for (const char* key : {"id", "p0", "p1", "planes", "angle_deg", "concave", "length"})
    EXPECT_TRUE(l.contains(key)) << key;
  EXPECT_TRUE(j["timings_ms"].contains("total"));
  EXPECT_TRUE(j["timings_ms"].contains("planes"));
}

// A pipe on a plate: --curves writes the seam as a paths file, the report lists
// the cylinder and the curve, and the seam lies on the simulator's true circle.
TEST_F(Cli, DetectEdgesWritesCurvesOfAPipe) {
  CliRun r = cli("generate pipe --distance 0.6 --seed 4 -o " + dir() + "/pipe.pcd --truth " + dir() + "/pipe.truth");
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli("detect-edges " + dir() + "/pipe.pcd -o " + dir() + "/pipe.lines --json " + dir() + "/pipe.json --curves " +
          dir() + "/pipe.paths");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("1 cylinders"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir() + "/pipe.json"));
  ASSERT_EQ(j["cylinders"].size(), 1u);
  for (const char* key : {"id", "axis_point", "axis", "radius", "inliers"})
    EXPECT_TRUE(j["cylinders"][0].contains(key)) << key;
  EXPECT_NEAR(j["cylinders"][0]["radius"].get<double>(), 0.0603 / 2, 0.001);
  ASSERT_FALSE(j["curves"].empty());
  for (const char* key : {"id", "kind", "center", "axis", "radius", "planes", "points"})
    EXPECT_TRUE(j["curves"][0].contains(key)) << key;
  EXPECT_EQ(j["planes"][0]["kind"], "plane");
  const seamline::seam::PathsFile paths = seamline::seam::readPathsFile(dir() + "/pipe.paths");
  EXPECT_EQ(paths.frame, "sensor");
  ASSERT_EQ(paths.seams.size(), j["curves"].size());
  const seamline::sim::Truth truth = seamline::sim::readTruthFile(dir() + "/pipe.truth");
  ASSERT_EQ(truth.curves.size(), 1u);
  // The concave curve (the seam) is on the true circle; the pipe's top end gives a convex one.
  int onTruth = 0;
  for (std::size_t k = 0; k < paths.seams.size(); ++k) {
    if (!j["curves"][k]["concave"].get<bool>()) continue;
    double worst = 0;
    for (const auto& q : paths.seams[k].points)
      worst = std::max(worst, seamline::testing::distanceToPolyline(q.position, truth.curves[0].points));
    EXPECT_LT(worst, 0.004) << "curve " << k;
    onTruth += worst < 0.004;
  }
  EXPECT_EQ(onTruth, 1);
}

TEST_F(Cli, CalibrationMapsToTheRobotFrame) {
  // A known transform: 90 deg about z, then a shift.
  write(dir() + "/calib.yaml",
        "rotation:\n  - [0, -1, 0]\n  - [1, 0, 0]\n  - [0, 0, 1]\ntranslation: [0.5, -0.2, 0.1]\nscale: 1\n");
  const CliRun s = cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/s.lines");
  const CliRun r =
      cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/r.lines --calibration " + dir() + "/calib.yaml");
  ASSERT_EQ(s.code, 0) << s.err;
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = seamline::readLinesFile(dir() + "/s.lines");
  const auto b = seamline::readLinesFile(dir() + "/r.lines");
  EXPECT_EQ(b.frame, "robot");
  EXPECT_NE(slurp(dir() + "/r.lines").find("# frame: robot"), std::string::npos);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const Eigen::Vector3d& p = a.lines[i].p0;
    const Eigen::Vector3d expected(-p.y() + 0.5, p.x() - 0.2, p.z() + 0.1);
    EXPECT_LT((b.lines[i].p0 - expected).norm(), 2e-6);
  }
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(cli("").code, 2);
  EXPECT_EQ(cli("frobnicate").code, 2);
  EXPECT_EQ(cli("detect-edges " + dir() + "/tj.pcd").code, 2);  // no -o
  EXPECT_EQ(cli("detect-edges -o x.txt").code, 2);              // no cloud
  EXPECT_EQ(cli("detect-edges " + dir() + "/tj.pcd -o x.txt --bogus").code, 2);
  EXPECT_EQ(cli("generate tjoint -o x.pcd --seed many").code, 2);
  EXPECT_EQ(cli("--help").code, 0);
}

TEST_F(Cli, ValuesOutsideTheirRangeAreUsageErrors) {
  const std::string out = guardedOutput();
  const std::string tj = dir() + "/tj.pcd";
  const std::pair<std::string, std::string> bad[] = {
      {"generate tjoint -o " + out + " --seed -5", "--seed"},
      {"generate tjoint -o " + out + " --seed 18446744073709551611", "--seed"},
      {"generate tjoint -o " + out + " --elevation 200", "--elevation"},
      {"generate tjoint -o " + out + " --distance nan", "--distance"},
      {"generate tjoint -o " + out + " --distance -1", "--distance"},
      {"generate tjoint -o " + out + " --resolution 99999x10", "--resolution"},
      {"generate teapot -o " + out, "SCENE"},
      {"generate tjoint -o " + out + " --sensor kinect2", "--sensor"},
      {"generate tjoint -o " + out + " -o " + dir() + "/other.pcd", "-o"},
      {"generate tjoint -o " + out + " --seed 1 --seed 2", "--seed"},
      {"extract-seam " + tj + " -o " + out + " --hue 4294967326:50", "--hue"},
      {"extract-seam " + tj + " -o " + out + " --hue 0:400", "--hue"},
      {"extract-seam " + tj + " -o " + out + " --sat 200:100", "--sat"},
      {"extract-seam " + tj + " -o " + out + " --hue red", "--hue"},
      {"extract-seam " + tj + " -o " + out + " --points 1", "--points"},
      {"capture --backend sim --clip -1 -o " + out, "--clip"},
      {"capture --backend sim --frames 0 -o " + out, "--frames"},
      {"capture --backend sim --frames 2.5 -o " + out, "--frames"},
      {"capture --backend kinect9 -o " + out, "--backend"},
      {"capture --backend sim --merge mean -o " + out, "--merge"},
      {"detect-edges " + tj + " -o " + out + " --scale 0", "--scale"},
      {"detect-edges " + tj + " -o " + out + " --json", "--json"},
  };
  for (const auto& [args, option] : bad) {
    const CliRun r = cli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("--help"), std::string::npos) << "points to the help: " << r.err;
  }
  EXPECT_EQ(slurp(out), "precious\n");
}

TEST_F(Cli, OptionsTakeTheirValueAfterAnEqualsSign) {
  const CliRun r = cli("capture --backend=sim --device=box --frames=3 -o " + dir() + "/eq.pcd");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("3 frame(s)"), std::string::npos) << r.out;
}

struct BadInput {
  std::string name;
  std::string file;  // written to the input path
  std::string contents;
  std::string config;  // optional config contents
  std::string expect;  // a word the message must contain
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliBadInput, ClearMessageExitOneOutputUntouched) {
  const BadInput& b = GetParam();
  const std::string input = dir() + "/" + b.file;
  if (b.file != "missing.pcd") write(input, b.contents);
  std::string args = "detect-edges " + input + " -o " + guardedOutput();
  if (b.name == "truncated") {
    const std::string whole = slurp(dir() + "/tj.pcd");
    write(input, whole.substr(0, whole.size() / 2));
  }
  if (!b.config.empty()) {
    write(dir() + "/bad.yaml", b.config);
    args = "detect-edges " + dir() + "/tj.pcd -o " + guardedOutput() + " --config " + dir() + "/bad.yaml";
  }
  const CliRun r = cli(args);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find(b.expect), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir() + "/keep-lines.txt"), "precious\n");
}

const std::string kHeader =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";

INSTANTIATE_TEST_SUITE_P(
    Inputs, CliBadInput,
    ::testing::Values(
        BadInput{"missing", "missing.pcd", "", "", "cannot open"}, BadInput{"empty", "empty.pcd", "", "", "empty"},
        BadInput{"garbage", "garbage.pcd",
                 "\x7f"
                 "ELF garbage bytes\n\x01\x02",
                 "", "cannot read"},
        BadInput{"truncated", "truncated.pcd", "", "", "cannot read"},
        BadInput{"all_nan", "nan.pcd", kHeader + "nan nan nan\nnan nan nan\nnan nan nan\n", "", "no valid points"},
        BadInput{"too_small", "small.pcd", kHeader + "0 0 1\n0.01 0 1\n0 0.01 1\n", "", "no plane"},
        BadInput{"inverted_passthrough", "", "", "passthrough:\n  x: [0.5, -0.5]\n", "passthrough.x"},
        BadInput{"wrong_type", "", "", "planes:\n  distance_threshold: thin\n", "planes.distance_threshold"}),
    [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

TEST_F(Cli, BadCalibrationFileIsAnErrorBeforeAnyOutput) {
  write(dir() + "/badcal.yaml", "rotation:\n  - [1, 1, 0]\n  - [0, 1, 0]\n  - [0, 0, 1]\ntranslation: [0, 0, 0]\n");
  const CliRun r =
      cli("detect-edges " + dir() + "/tj.pcd -o " + guardedOutput() + " --calibration " + dir() + "/badcal.yaml");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("not a rotation"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir() + "/keep-lines.txt"), "precious\n");
}

// Seven marks under a known transform (90 deg about z, a shift), 0.3 mm noise.
std::string pairsCsv(bool withBadPair) {
  std::string s = "# calibration marks\nxs,ys,zs,xr,yr,zr\n";
  const double pts[7][3] = {{0.1, -0.2, 0.7},  {-0.15, 0.1, 0.8},   {0.2, 0.15, 0.65}, {-0.1, -0.1, 0.9},
                            {0.05, 0.2, 0.95}, {0.25, -0.05, 0.85}, {-0.2, 0.0, 0.72}};
  const double noise[7] = {0.0003, -0.0002, 0.0001, -0.0003, 0.0002, 0.0, -0.0001};
  for (int i = 0; i < 7; ++i) {
    const double x = pts[i][0], y = pts[i][1], z = pts[i][2];
    double rx = -y + 0.5 + noise[i], ry = x - 0.2 - noise[(i + 3) % 7], rz = z + 0.1 + noise[(i + 5) % 7];
    if (withBadPair && i == 3) ry += 0.015;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", x, y, z, rx, ry, rz);
    s += buf;
  }
  return s;
}

TEST_F(Cli, CalibrateThenDetectEdgesInTheRobotFrame) {
  write(dir() + "/pairs.csv", pairsCsv(false));
  const CliRun c = cli("calibrate " + dir() + "/pairs.csv -o " + dir() + "/cal.yaml --json " + dir() + "/cal.json");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("rms"), std::string::npos);
  EXPECT_NE(c.out.find("leave-one-out"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(dir() + "/cal.json"));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"pairs", "quaternion", "rms", "rotation", "scale", "translation"}));
  EXPECT_LT(j["rms"].get<double>(), 0.001);
  EXPECT_EQ(j["pairs"].size(), 7u);
  // The calibration, used by detect-edges, maps the lines as the known transform does.
  const CliRun s = cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/cs.lines");
  const CliRun r =
      cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/cr.lines --calibration " + dir() + "/cal.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = seamline::readLinesFile(dir() + "/cs.lines");
  const auto b = seamline::readLinesFile(dir() + "/cr.lines");
  EXPECT_EQ(b.frame, "robot");
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const Eigen::Vector3d& p = a.lines[i].p1;
    EXPECT_LT((b.lines[i].p1 - Eigen::Vector3d(-p.y() + 0.5, p.x() - 0.2, p.z() + 0.1)).norm(), 0.001);
  }
}

TEST_F(Cli, CalibrateFlagsAMismeasuredPair) {
  write(dir() + "/bad-pairs.csv", pairsCsv(true));
  const CliRun c = cli("calibrate " + dir() + "/bad-pairs.csv -o " + dir() + "/cal2.yaml");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("warning: pair 4"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("<- check"), std::string::npos);
}

TEST_F(Cli, CalibrateBadInputExitsOneAndKeepsTheOutput) {
  const std::string out = guardedOutput();
  write(dir() + "/two.csv", "0,0,1,1,2,3\n0.1,0,1,1.1,2,3\n");
  CliRun r = cli("calibrate " + dir() + "/two.csv -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("at least 3 control points that are not collinear; got 2"), std::string::npos) << r.err;
  write(dir() + "/line.csv", "0,0,1,1,2,3\n0.1,0,1,1.1,2,3\n0.2,0,1,1.2,2,3\n0.3,0,1,1.3,2,3\n");
  r = cli("calibrate " + dir() + "/line.csv -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("collinear"), std::string::npos) << r.err;
  write(dir() + "/text.csv", "0,0,1,1,2,3\n0,zero,1,1,2,3\n0.2,0,1,1.2,2,3\n");
  r = cli("calibrate " + dir() + "/text.csv -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
  r = cli("calibrate " + dir() + "/missing.csv -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(cli("calibrate " + dir() + "/two.csv").code, 2);
  EXPECT_EQ(slurp(out), "precious\n");
}

TEST_F(Cli, CaptureSimRecordAndPlayBack) {
  const std::string rec = dir() + "/rec";
  CliRun r = cli("capture --backend sim --device corner --frames 3 --record " + rec + " -o " + dir() + "/cap.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli("capture --backend playback --input " + rec + " -o " + dir() + "/play.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(dir() + "/cap.pcd"), slurp(dir() + "/play.pcd"))
      << "recording then playing back gives the same cloud";
  EXPECT_NE(slurp(dir() + "/cap.pcd").find("WIDTH 640\nHEIGHT 480"), std::string::npos) << "organized";
  r = cli("capture --backend openni2 --device Dummy --frames 2 -o " + dir() + "/dummy.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(dir() + "/dummy.pcd").find("WIDTH 320\nHEIGHT 240"), std::string::npos);
  r = cli("capture --list");
  EXPECT_EQ(r.code, 0);
  // What is there, no test device as an entry; how to open it is said once.
  EXPECT_EQ(r.out.find("  Dummy  ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--device Dummy"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("freenect:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sim: the simulated sensor"), std::string::npos) << r.out;
}

TEST_F(Cli, PlaybackOfABrokenRecordingFailsNamingTheFrame) {
  const std::string rec = dir() + "/rec-broken";
  CliRun r = cli("capture --backend sim --device box --frames 3 --record " + rec + " -o " + dir() + "/b.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(std::remove((rec + "/depth/000001.png").c_str()), 0);
  const std::string out = guardedOutput();
  r = cli("capture --backend playback --input " + rec + " -o " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("frame 2 of 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("000001.png"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "precious\n");
  // The end of a whole recording still ends a longer request.
  r = cli("capture --backend sim --device box --frames 2 --record " + dir() + "/rec-short -o " + dir() + "/s.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli("capture --backend playback --input " + dir() + "/rec-short --frames 5 -o " + dir() + "/s2.pcd");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 frame(s)"), std::string::npos) << r.out;
}

TEST_F(Cli, CaptureBadInput) {
  const std::string out = guardedOutput();
  CliRun r = cli("capture --list");
  const bool realsense = r.out.find("realsense:\n  not built") == std::string::npos;
  r = cli("capture --backend realsense -o " + out);
  EXPECT_EQ(r.code, 1);
  if (!realsense) {
    EXPECT_NE(r.err.find("no RealSense support"), std::string::npos) << r.err;
  }
  r = cli("capture --backend playback --input " + dir() + "/no-such-recording -o " + out);
  EXPECT_EQ(r.code, 1);
  r = cli("capture --backend sim --device teapot -o " + out);
  EXPECT_EQ(r.code, 1);
  r = cli("capture --backend openni2 --device no-such-device -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(cli("capture --backend sim").code, 2);
  EXPECT_EQ(cli("capture --backend sim --overwrite -o " + out).code, 2) << "--overwrite without --record";
  EXPECT_EQ(slurp(out), "precious\n");
}

TEST_F(Cli, ExtractSeamWritesThePathAndReport) {
  CliRun r = cli("generate butt --sensor d435 --distance 0.3 --elevation 70 --marker blue -o " + dir() + "/butt.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  r = cli("extract-seam " + dir() + "/butt.pcd --hue 110:120 --sat 110:255 --points 50 -o " + dir() +
          "/butt.path --json " + dir() + "/butt.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string path = slurp(dir() + "/butt.path");
  EXPECT_EQ(path.rfind("# seamline path v1\n# frame: sensor\n", 0), 0u);
  int rows = 0;
  for (std::size_t at = path.find('\n'); at != std::string::npos; at = path.find('\n', at + 1)) ++rows;
  EXPECT_EQ(rows, 3 + 50);
  const auto j = nlohmann::json::parse(slurp(dir() + "/butt.json"));
  for (const char* key : {"counts", "spline", "residual_rms", "points", "timings_ms"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["timings_ms"].contains("total"));
  write(dir() + "/shift.yaml", "rotation:\n  - [1, 0, 0]\n  - [0, 1, 0]\n  - [0, 0, 1]\ntranslation: [1, 2, 3]\n");
  r = cli("extract-seam " + dir() + "/butt.pcd --hue 110:120 --sat 110:255 -o " + dir() + "/robot.path --calibration " +
          dir() + "/shift.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(dir() + "/robot.path").find("# frame: robot"), std::string::npos);
}

TEST_F(Cli, ExtractSeamBadInput) {
  const std::string out = guardedOutput();
  CliRun r = cli("extract-seam " + dir() + "/tj.pcd --hue 110:120 -o " + out);  // the T joint is grey steel
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("marker's colour"), std::string::npos) << r.err;
  write(dir() + "/nocolour.xyz", "0 0 1\n0.1 0 1\n0 0.1 1\n");
  r = cli("extract-seam " + dir() + "/nocolour.xyz -o " + out);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no colour field"), std::string::npos) << r.err;
  r = cli("extract-seam " + dir() + "/tj.pcd --sat 200:100 -o " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("inverted"), std::string::npos) << r.err;
  write(dir() + "/inverted.yaml", "seam:\n  sat: [200, 100]\n");
  r = cli("extract-seam " + dir() + "/tj.pcd --config " + dir() + "/inverted.yaml -o " + out);
  EXPECT_EQ(r.code, 1) << "inverted limits in a config file are an input error";
  EXPECT_NE(r.err.find("inverted"), std::string::npos) << r.err;
  EXPECT_EQ(cli("extract-seam " + dir() + "/tj.pcd").code, 2);
  EXPECT_EQ(slurp(out), "precious\n");
}

TEST_F(Cli, UnknownConfigKeyWarnsButRuns) {
  write(dir() + "/warn.yaml", "planes:\n  voxel_size: 0.005\n  flavour: 3\n");
  const CliRun r = cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/w.lines --config " + dir() + "/warn.yaml");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("planes.flavour"), std::string::npos);
}

// Defect 1: a run that fails on one output replaces none.
TEST_F(Cli, AFailingSecondOutputLeavesTheFirstAlone) {
  const std::string keep = guardedOutput();
  const std::string missing = dir() + "/missing/dir/r.json";
  const std::string tj = dir() + "/tj.pcd";
  write(dir() + "/pairs-ok.csv", pairsCsv(false));
  const std::string runs[] = {
      "detect-edges " + tj + " -o " + keep + " --json " + missing,
      "extract-seam " + dir() + "/butt-e.pcd --hue 110:120 --sat 110:255 -o " + keep + " --json " + missing,
      "calibrate " + dir() + "/pairs-ok.csv -o " + keep + " --json " + missing,
      "generate tjoint -o " + keep + " --truth " + missing,
      "capture --backend sim --device box --frames 1 -o " + keep + " --record " + dir() + "/missing/rec",
      "detect-edges " + tj + " -o " + keep + " --json " + keep,
  };
  ASSERT_EQ(
      cli("generate butt --sensor d435 --distance 0.3 --elevation 70 --marker blue -o " + dir() + "/butt-e.pcd").code,
      0);
  for (const auto& args : runs) {
    const CliRun r = cli(args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_EQ(slurp(keep), "precious\n") << args;
  }
  // The outputs are checked before anything is read: with a missing input too, the
  // message is about the output.
  const std::string noInput = dir() + "/no-such-cloud.pcd";
  for (const std::string& args : {"detect-edges " + noInput + " -o " + keep + " --json " + missing,
                                  "extract-seam " + noInput + " -o " + keep + " --json " + missing,
                                  "calibrate " + dir() + "/no-such.csv -o " + keep + " --json " + missing}) {
    const CliRun r = cli(args);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_NE(r.err.find("cannot write --json"), std::string::npos) << args << "\n" << r.err;
  }
  // And nothing temporary is left behind.
  DIR* d = opendir(dir().c_str());
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    EXPECT_EQ(name.find(".old-"), std::string::npos) << name;
  }
  closedir(d);
}

TEST_F(Cli, ARunNeverReplacesItsOwnInput) {
  const std::string copy = dir() + "/self.pcd";
  write(copy, slurp(dir() + "/tj.pcd"));
  const std::string before = slurp(copy);
  symlink(copy.c_str(), (dir() + "/self-link.pcd").c_str());
  link(copy.c_str(), (dir() + "/self-hard.pcd").c_str());
  for (const std::string out : {"self.pcd", "self-link.pcd", "self-hard.pcd", "./self.pcd"}) {
    const CliRun r = cli("detect-edges " + copy + " -o " + dir() + "/" + out);
    EXPECT_EQ(r.code, 1) << out;
    EXPECT_NE(r.err.find("its own input"), std::string::npos) << out << ": " << r.err;
  }
  EXPECT_EQ(slurp(copy), before);
  write(dir() + "/self.yaml", "planes:\n  voxel_size: 0.005\n");
  EXPECT_EQ(cli("detect-edges " + copy + " -o " + dir() + "/self.yaml --config " + dir() + "/self.yaml").code, 1);
  EXPECT_EQ(slurp(dir() + "/self.yaml"), "planes:\n  voxel_size: 0.005\n");
}

TEST_F(Cli, ASymlinkedOutputStaysALink) {
  mkdir((dir() + "/target").c_str(), 0755);
  write(dir() + "/target/lines.txt", "old\n");
  unlink((dir() + "/linked-lines.txt").c_str());
  ASSERT_EQ(symlink("target/lines.txt", (dir() + "/linked-lines.txt").c_str()), 0);
  const CliRun r = cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/linked-lines.txt");
  ASSERT_EQ(r.code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(lstat((dir() + "/linked-lines.txt").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(slurp(dir() + "/target/lines.txt").rfind("# seamline lines v1", 0), 0u);
}

TEST_F(Cli, ARecordingIsReplacedOnlyWithOverwriteAndOnlyWhenTheRunSucceeds) {
  const std::string rec = dir() + "/rec-keep";
  CliRun r = cli("capture --backend sim --device box --frames 3 --record " + rec + " -o " + dir() + "/k.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string assoc = slurp(rec + "/associations.txt");
  // Not without --overwrite.
  r = cli("capture --backend sim --device corner --frames 1 --record " + rec + " -o " + dir() + "/k2.pcd");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  // Not when the run fails later (here: on -o).
  r = cli("capture --backend sim --device corner --frames 1 --record " + rec + " --overwrite -o " + dir() +
          "/missing/k.pcd");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(slurp(rec + "/associations.txt"), assoc);
  r = cli("capture --backend sim --device teapot --frames 1 --record " + rec + " --overwrite -o " + dir() + "/k3.pcd");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(slurp(rec + "/associations.txt"), assoc);
  // With it: the new recording, and no stray frames of the old one.
  r = cli("capture --backend sim --device corner --frames 1 --record " + rec + " --overwrite -o " + dir() + "/k4.pcd");
  ASSERT_EQ(r.code, 0) << r.err;
  struct stat st {};
  EXPECT_EQ(stat((rec + "/depth/000000.png").c_str(), &st), 0);
  EXPECT_NE(stat((rec + "/depth/000001.png").c_str(), &st), 0) << "a frame of the old recording is left";
  r = cli("capture --backend playback --input " + rec + " -o " + dir() + "/k5.pcd");
  EXPECT_NE(r.out.find("1 frame(s)"), std::string::npos) << r.out;
  // A folder of other files is never replaced.
  mkdir((dir() + "/notes").c_str(), 0755);
  write(dir() + "/notes/todo.txt", "keep me\n");
  r = cli("capture --backend sim --device box --frames 1 --record " + dir() + "/notes --overwrite -o " + dir() +
          "/k6.pcd");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(slurp(dir() + "/notes/todo.txt"), "keep me\n");
}

// Defect 6: a cloud in millimetres is named as such, and --scale reads it.
TEST_F(Cli, ACloudInMillimetresIsDetectedAndScaleReadsIt) {
  seamline::PointCloud c = seamline::loadCloud(dir() + "/tj.pcd");
  seamline::scaleCloud(c, 1000.0);
  seamline::saveCloudPcd(c, dir() + "/tj-mm.pcd");
  const std::string keep = guardedOutput();
  CliRun r = cli("detect-edges " + dir() + "/tj-mm.pcd -o " + keep);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("millimetres"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--scale 0.001"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(keep), "precious\n");
  r = cli("detect-edges " + dir() + "/tj-mm.pcd -o " + dir() + "/mm.lines --scale 0.001");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(cli("detect-edges " + dir() + "/tj.pcd -o " + dir() + "/m.lines").code, 0);
  const auto a = seamline::readLinesFile(dir() + "/m.lines");
  const auto b = seamline::readLinesFile(dir() + "/mm.lines");
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) EXPECT_LT((a.lines[i].p0 - b.lines[i].p0).norm(), 1e-4);
  r = cli("extract-seam " + dir() + "/tj-mm.pcd -o " + keep);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("millimetres"), std::string::npos) << r.err;
}

TEST_F(Cli, ACloudBeyondTheVoxelKeysIsAClearError) {
  // One point 10 km away: inside the units check's percentiles, but beyond the
  // 2^20 voxels of 5 mm (5.2 km) that a key holds.
  std::string text;
  const seamline::PointCloud c = seamline::loadCloud(dir() + "/tj.pcd");
  char buf[96];
  for (const auto& p : c.points) {
    if (!seamline::isFinite(p)) continue;
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f\n", p.x(), p.y(), p.z());
    text += buf;
  }
  write(dir() + "/far.xyz", text + "10000 0 1\n");
  const std::string keep = guardedOutput();
  const CliRun r = cli("detect-edges " + dir() + "/far.xyz -o " + keep);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("planes.voxel_size"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(keep), "precious\n");
  write(dir() + "/far.yaml", "passthrough:\n  x: [-5, 5]\n");
  EXPECT_EQ(cli("detect-edges " + dir() + "/far.xyz -o " + dir() + "/far.lines --config " + dir() + "/far.yaml").code,
            0)
      << "the passthrough limits cut the far point off";
}

}  // namespace
