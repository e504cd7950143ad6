// The Kinect v1 backend (libfreenect) without hardware: the test writes a
// fakenect dump of a simulated Kinect (raw 11-bit disparity and RGB, as
// fakenect's recorder writes them) and captures it through the real backend,
// with libfreenect's fakenect player loaded in the library's place (ctest sets
// LD_LIBRARY_PATH to its folder). The seams of the captured cloud are checked
// against the simulator's truth.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "capture/capture_source.h"
#include "capture/frame_processing.h"
#include "capture/freenect/freenect_source.h"
#include "core/errors.h"
#include "edges/edge_pipeline.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

namespace seamline::capture {
namespace {

namespace fs = std::filesystem;

SimParams kinectParams(std::uint64_t seed) {
  SimParams sp;
  sp.sensor = SensorKind::Kinect;
  sp.focal_px = kinectV1DepthIntrinsics().fx;  // the IR camera
  sp.distance = 0.8;
  sp.seed = seed;
  return sp;
}

// One fakenect dump: frame k is the simulator's seed k, its depth as raw
// disparity, its colour projected into the RGB camera (which sits beside the
// IR camera, so the colour image is the registered view of the same scene).
std::string writeDump(const std::string& name, int frames, sim::Truth* truth) {
  const fs::path dir = fs::temp_directory_path() / ("seamline-fakenect-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream index(dir / "INDEX.txt");
  const Intrinsics ck = kinectV1ColorIntrinsics();
  const Eigen::Isometry3d toColor = kinectV1DepthToColor();
  for (int k = 0; k < frames; ++k) {
    const sim::SimOutput s = sim::simulate("tjoint", kinectParams(100 + k));
    if (k == 0 && truth) *truth = s.truth;
    std::vector<std::uint16_t> raw(640 * 480, 2047);
    std::vector<std::uint8_t> rgb(640 * 480 * 3, 0);
    std::vector<float> zbuf(640 * 480, 1e9f);
    for (std::size_t i = 0; i < s.cloud.size(); ++i) {
      const Eigen::Vector3f& p = s.cloud.points[i];
      if (!isFinite(p)) continue;
      raw[i] = kinectV1MetresToRaw(p.z());
      const Eigen::Vector3d c = toColor * p.cast<double>();
      const int u = static_cast<int>(std::lround(ck.fx * c.x() / c.z() + ck.cx));
      const int v = static_cast<int>(std::lround(ck.fy * c.y() / c.z() + ck.cy));
      if (u < 0 || v < 0 || u >= 640 || v >= 480 || c.z() >= zbuf[v * 640 + u]) continue;
      zbuf[v * 640 + u] = static_cast<float>(c.z());
      const Rgb col = s.cloud.colors[i];
      rgb[3 * (v * 640 + u)] = col.r;
      rgb[3 * (v * 640 + u) + 1] = col.g;
      rgb[3 * (v * 640 + u) + 2] = col.b;
    }
    // fakenect's names: TYPE-TIME-TIMESTAMP-...; it sleeps the time differences.
    char dname[64], rname[64];
    std::snprintf(dname, sizeof dname, "d-%.6f-%u-depth.pgm", 1.0 + 0.002 * k, 1000u * k);
    std::snprintf(rname, sizeof rname, "r-%.6f-%u-rgb.ppm", 1.001 + 0.002 * k, 1000u * k);
    std::ofstream d(dir / dname, std::ios::binary);
    d << "P5 640 480 65535\n";
    d.write(reinterpret_cast<const char*>(raw.data()), static_cast<std::streamsize>(raw.size() * 2));
    std::ofstream r(dir / rname, std::ios::binary);
    r << "P6 640 480 255\n";
    r.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
    index << dname << "\n" << rname << "\n";
  }
  return dir.string();
}

TEST(Freenect, TheFakenectPlayerIsLoaded) {
  // Without it the other tests would talk to USB; ctest sets LD_LIBRARY_PATH.
  ASSERT_TRUE(freenectIsFakenect()) << "run through ctest (LD_LIBRARY_PATH must name libfreenect's fakenect folder)";
  const auto b = availableBackends();
  EXPECT_NE(std::find(b.begin(), b.end(), "freenect"), b.end());
}

TEST(Freenect, DisparityConversionRoundTrips) {
  for (double z : {0.5, 0.8, 1.2, 2.5}) {
    const std::uint16_t raw = kinectV1MetresToRaw(z);
    // One disparity step is z^2 * 3.07 mm/m^2 deep: the round trip is within half of it.
    EXPECT_NEAR(kinectV1RawToMetres(raw), z, 0.5 * z * z * 0.0030711 + 1e-6) << z;
  }
  EXPECT_EQ(kinectV1RawToMetres(2047), 0.0);
  EXPECT_EQ(kinectV1RawToMetres(0), 0.0);
}

TEST(Freenect, CapturesADumpThroughTheBackendWithTheSeamsInPlace) {
  sim::Truth truth;
  const std::string dir = writeDump("tjoint", 3, &truth);
  setenv("FAKENECT_PATH", dir.c_str(), 1);
  auto source = makeCaptureSource("freenect", CaptureOptions{});
  const auto devices = source->listDevices();
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_NE(devices[0].name.find("fakenect"), std::string::npos) << devices[0].name;
  source->open(devices[0].uri);
  source->start();
  std::vector<RgbdFrame> frames;
  for (int k = 0; k < 5; ++k) {
    RgbdFrame f;
    const GrabResult r = source->grab(f);
    if (!r.ok) {
      EXPECT_TRUE(r.end) << r.error;
      break;
    }
    frames.push_back(std::move(f));
  }
  source->stop();
  ASSERT_EQ(frames.size(), 3u) << "every frame of the dump, then its end";
  const RgbdFrame& f = frames[0];
  EXPECT_EQ(f.depth_intrinsics.width, 640);
  EXPECT_EQ(f.color.size(), 640u * 480u);
  EXPECT_EQ(f.depth_scale, 0.001);

  // Depth values: the simulator's depth through the Kinect's disparity steps.
  const sim::SimOutput s = sim::simulate("tjoint", kinectParams(100));
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s.cloud.size(); i += 97) {
    const float z = s.cloud.points[i].z();
    if (!std::isfinite(z)) {
      EXPECT_EQ(f.depth[i], 0) << i;
      continue;
    }
    EXPECT_NEAR(f.depth[i] * 0.001, z, 0.6 * z * z * 0.0030711 + 0.0006) << "pixel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000u);

  // The merged cloud is in the colour camera's frame: the truth moved there.
  const PointCloud cloud = mergeFrames(frames, MergeMode::Median, CloudOptions{});
  EXPECT_EQ(cloud.width, 640u);
  EXPECT_TRUE(cloud.hasColor());
  const Eigen::Isometry3d toColor = kinectV1DepthToColor();
  for (auto& e : truth.edges) {
    e.p0 = toColor * e.p0;
    e.p1 = toColor * e.p1;
  }
  const edges::EdgeResult r = edges::runEdgePipeline(cloud, EdgeConfig{});
  const testing::SceneScore score = testing::scoreEdges(truth, r.lines);
  SCOPED_TRACE(score.describe());
  ASSERT_FALSE(score.seams.empty());
  for (const auto& m : score.seams) {
    ASSERT_TRUE(m.found);
    EXPECT_TRUE(r.lines[m.line].concave);
    EXPECT_LT(m.angle_deg, 1.0);
    EXPECT_LT(m.position_mm, 2.0);  // disparity steps of 2 mm at 0.8 m, registration by nominal values
  }
  fs::remove_all(dir);
}

TEST(Freenect, ABrokenDumpIsAnErrorNotAnExit) {
  // fakenect itself would end the process: the backend checks the dump first.
  const std::string dir = writeDump("broken", 1, nullptr);
  std::ofstream(fs::path(dir) / "INDEX.txt", std::ios::app) << "d-2.000000-5000-missing.pgm\n";
  setenv("FAKENECT_PATH", dir.c_str(), 1);
  FreenectSource s;
  EXPECT_TRUE(s.listDevices().empty()) << "a broken dump is no device";
  try {
    s.open("");
    FAIL() << "opened a broken dump";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.pgm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FreenectSource().open("x"), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seamline::capture
