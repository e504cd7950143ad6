// seamline-cli capture from an OpenNI2 .oni recording, run as a process: the
// cloud of the recorded frames, and a recording Debian's player cannot play.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_run.h"
#include "core/cloud_io.h"
#include "support/oni_writer.h"

namespace {

using namespace seamline;
using e2e::slurp;

std::string dir() { return e2e::dir("seamline-e2e-capture-"); }
e2e::CliRun cli(const std::string& args) { return e2e::runCli(dir(), args); }

// Three frames of a plane at 1.000, 1.010 and 1.005 m: the median of each
// pixel, 1.005 m, needs all three.
test::OniStreamData planeRecording() {
  test::OniStreamData s;
  s.width = 64;
  s.height = 48;
  s.hfov = 1.0225;
  s.vfov = 0.7959;
  for (std::uint16_t mm : {1000, 1010, 1005}) {
    s.depthFrames.emplace_back(static_cast<std::size_t>(s.width) * s.height, mm);
    s.timestampsUs.push_back(1000 + 33333 * s.timestampsUs.size());
  }
  return s;
}

TEST(CliCapture, OniRecordingGivesTheCloudOfItsFrames) {
  const std::string oni = dir() + "/plane.oni", out = dir() + "/plane.pcd";
  test::writeOni(oni, {planeRecording()});
  const e2e::CliRun r = cli("capture --backend openni2 --device " + oni + " --frames 5 -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("3 frame(s) from openni2"), std::string::npos)
      << "the recording's end ends the capture: " << r.out;
  const PointCloud c = loadCloud(out);
  ASSERT_EQ(c.width, 64u);
  ASSERT_EQ(c.height, 48u);
  EXPECT_EQ(countFinite(c), 64u * 48u);
  for (const auto& p : c.points) ASSERT_NEAR(p.z(), 1.005, 1e-6);
  // The pinhole of the recorded field of view: the corner pixel's ray.
  const double fx = 32 / std::tan(1.0225 / 2);
  EXPECT_NEAR(c.points.front().x(), -1.005 * 31.5 / fx, 1e-4);
}

TEST(CliCapture, OniRecordingWithoutTheCroppingPropertyIsAnErrorNamingIt) {
  test::OniStreamData s = planeRecording();
  s.croppingProperty = false;  // as openni::Recorder writes the Dummy device
  const std::string oni = dir() + "/dummy-like.oni", out = dir() + "/keep.pcd";
  test::writeOni(oni, {s});
  e2e::write(out, "precious\n");
  const e2e::CliRun r = cli("capture --backend openni2 --device " + oni + " -o " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("without the cropping property"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "precious\n");
}

}  // namespace
