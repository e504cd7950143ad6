// Real parts through the command line (issue 22): generate's part flags and
// --views, and detect-edges' joint, fit-up and confidence in the JSON report
// and the lines file's comment rows; views that were not registered into one
// frame are warned of.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "cli_run.h"
#include "core/cloud_io.h"
#include "core/lines_file.h"

namespace {

using seamline::e2e::CliRun;
using seamline::e2e::slurp;

std::string dir() { return seamline::e2e::dir("seamline-e2e-parts-"); }

CliRun cli(const std::string& args) { return seamline::e2e::runCli(dir(), args); }

// A 6 mm web from two poses 180 deg apart: web-1.pcd and web-2.pcd, detected
// together, give both fillets at the web's feet (y = +-3 mm, z = 10 mm on the
// base plate), each a fillet joint.
TEST(CliParts, TwoViewsOfAThinWebGiveBothFillets) {
  const CliRun g = cli("generate tjoint --thickness 0.006 --views 2 --seed 46 -o " + dir() + "/web.pcd");
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_NE(g.out.find("2 views"), std::string::npos) << g.out;
  const CliRun r = cli("detect-edges " + dir() + "/web-1.pcd " + dir() + "/web-2.pcd -o " + dir() +
                       "/web.lines --json " + dir() + "/web.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir() + "/web.json"));
  int fillets = 0;
  for (const auto& l : j["lines"]) {
    ASSERT_TRUE(l.contains("joint") && l.contains("fitup") && l.contains("confidence")) << l.dump();
    for (const char* key : {"gap", "high_low", "weld_metal", "tacks"}) EXPECT_TRUE(l["fitup"].contains(key)) << key;
    const double y = 0.5 * (l["p0"][1].get<double>() + l["p1"][1].get<double>());
    const double z = 0.5 * (l["p0"][2].get<double>() + l["p1"][2].get<double>());
    fillets += l["joint"] == "fillet" && std::abs(std::abs(y) - 0.003) < 0.001 && std::abs(z - 0.010) < 0.001;
  }
  EXPECT_EQ(fillets, 2) << j["lines"].dump();
  // Each line's comment row says its joint and fit-up in mm.
  const std::string lines = slurp(dir() + "/web.lines");
  EXPECT_NE(lines.find("# seam 0: fillet, gap "), std::string::npos) << lines;
  EXPECT_NE(lines.find("# seam 1: fillet, gap "), std::string::npos) << lines;
  EXPECT_NE(lines.find(", confidence "), std::string::npos) << lines;
  EXPECT_EQ(seamline::readLinesFile(dir() + "/web.lines").lines.size(), j["lines"].size());
}

// A butt joint with a 3 mm root gap: one butt seam, its gap measured.
TEST(CliParts, ButtJointReportsItsGap) {
  const CliRun g =
      cli("generate buttjoint --gap 0.003 --distance 0.6 --azimuth -20 --no-table --seed 48 -o " + dir() + "/butt.pcd");
  ASSERT_EQ(g.code, 0) << g.err;
  const CliRun r =
      cli("detect-edges " + dir() + "/butt.pcd -o " + dir() + "/butt.lines --json " + dir() + "/butt.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir() + "/butt.json"));
  int butts = 0;
  for (const auto& l : j["lines"]) {
    if (l["joint"] != "butt") continue;
    ++butts;
    EXPECT_NEAR(l["fitup"]["gap"].get<double>(), 0.003, 0.0005);
    EXPECT_GT(l["confidence"].get<double>(), 0.0);
    EXPECT_LE(l["confidence"].get<double>(), 1.0);
  }
  EXPECT_EQ(butts, 1) << j["lines"].dump();
}

// Two captures of one part that were not registered into one frame (the second
// 3 m off the first) share almost nothing: detect-edges says so on stderr,
// naming the capture; the same capture twice (registered) gives no warning.
TEST(CliParts, UnregisteredViewsAreWarnedOfOnStderr) {
  const std::string a = std::string(SEAMLINE_SOURCE_DIR) + "/data/samples/tjoint_kinect.pcd";
  seamline::PointCloud moved = seamline::loadCloud(a);
  for (auto& p : moved.points) p.x() += 3.0f;
  const std::string b = dir() + "/unregistered.pcd";
  seamline::saveCloudPcd(moved, b);
  const CliRun r = cli("detect-edges " + a + " " + b + " -o " + dir() + "/two.lines");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("'" + b + "' overlaps the other clouds in only 0 % of its"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("are the clouds registered into one frame?"), std::string::npos) << r.err;
  const CliRun same = cli("detect-edges " + a + " " + a + " -o " + dir() + "/same.lines");
  ASSERT_EQ(same.code, 0) << same.err;
  EXPECT_EQ(same.err.find("overlaps the other clouds"), std::string::npos) << same.err;
}

}  // namespace
