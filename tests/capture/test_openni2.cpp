// The OpenNI2 backend against Debian's libopenni2: its Dummy device and .oni
// recordings played by its OniFile driver (no hardware).
#include <gtest/gtest.h>

#include <OpenNI.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "capture/frame_processing.h"
#include "capture/openni2/openni2_source.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "support/oni_writer.h"

namespace seamline {
namespace {

using namespace capture;
using test::OniStreamData;

std::string tempOni(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("seamline-" + std::to_string(getpid()) + "-" + name + ".oni"))
      .string();
}

// Frames that differ from each other and from pixel to pixel, so that a frame
// played twice, skipped, shifted or mixed with another shows.
OniStreamData depthStream(int width, int height, int frames) {
  OniStreamData s;
  s.width = width;
  s.height = height;
  s.hfov = 1.0225;  // the Kinect's 58.6 deg
  s.vfov = 0.7959;
  for (int k = 0; k < frames; ++k) {
    std::vector<std::uint16_t> d(static_cast<std::size_t>(width) * height);
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = static_cast<std::uint16_t>(500 + (i * 7 + k * 131) % 3500);
    d[static_cast<std::size_t>(k)] = 0;  // a hole: no return
    s.depthFrames.push_back(d);
    s.timestampsUs.push_back(1000 + 33333ull * k);
  }
  return s;
}

bool enumerated(const std::string& uri) {
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  for (int i = 0; i < list.getSize(); ++i)
    if (uri == list[i].getUri()) return true;
  return false;
}

TEST(OpenNI2, EveryListedDeviceOpensAndOnlyConnectedOnesAreListed) {
  // The list is what --list prints and what a user picks from: each entry must
  // open, and neither the Dummy test device nor a recording is an entry of it,
  // also after they were opened (OpenNI2 enumerates what was opened once).
  const std::string path = tempOni("listed");
  test::writeOni(path, {depthStream(32, 24, 1)});
  OpenNI2Source dummy, recording;
  ASSERT_NO_THROW(dummy.open("Dummy")) << "Debian's libopenni2 ships the Dummy driver; it opens by name";
  ASSERT_NO_THROW(recording.open(path));
  ASSERT_TRUE(enumerated("Dummy") && enumerated(path)) << "OpenNI2 lists both now: the backend must not";
  OpenNI2Source lister;
  const auto devices = lister.listDevices();
  for (const auto& d : devices) {
    EXPECT_NE(d.uri, "Dummy") << "the test device is not a connected sensor";
    EXPECT_NE(d.uri, path) << "a recording is not a connected sensor";
    OpenNI2Source s;
    EXPECT_NO_THROW(s.open(d.uri)) << d.uri;
  }
  std::remove(path.c_str());
}

// An .oni file recorded by openni::Recorder from the Dummy device plays back as
// a device (OpenNI2's OniFile driver): the same depth values, then its end.
TEST(OpenNI2, OniRecordingOpensAsADevice) {
  const std::string path = (std::filesystem::temp_directory_path() / ("seamline-" + std::to_string(getpid()) + ".oni")).string();
  std::remove(path.c_str());
  ASSERT_EQ(openni::OpenNI::initialize(), openni::STATUS_OK);
  int recorded = 0;
  {
    openni::Device dev;
    ASSERT_EQ(dev.open("Dummy"), openni::STATUS_OK);
    openni::VideoStream depth;
    ASSERT_EQ(depth.create(dev, openni::SENSOR_DEPTH), openni::STATUS_OK);
    openni::Recorder rec;
    ASSERT_EQ(rec.create(path.c_str()), openni::STATUS_OK);
    ASSERT_EQ(rec.attach(depth), openni::STATUS_OK);
    ASSERT_EQ(depth.start(), openni::STATUS_OK);
    ASSERT_EQ(rec.start(), openni::STATUS_OK);
    openni::VideoStream* streams[] = {&depth};
    while (recorded < 5) {
      int ready = -1;
      ASSERT_EQ(openni::OpenNI::waitForAnyStream(streams, 1, &ready, 2000), openni::STATUS_OK);
      openni::VideoFrameRef f;
      ASSERT_EQ(depth.readFrame(&f), openni::STATUS_OK);
      ++recorded;
    }
    rec.stop();
    depth.stop();
    // The Dummy driver's frame thread outlives stop() (docs/capture.md).
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    rec.destroy();
    depth.destroy();
    dev.close();
  }
  OpenNI2Source s;
  s.open(path);
  const auto modes = s.videoModes();
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(modes.front().width, 320) << "the recorded stream's mode";
  s.start();
  // Debian's OpenNI2 2.2 OniFile player delivers no frame from recordings of the
  // Dummy device (waitForAnyStream times out, readFrame blocks: seen at speeds
  // -1, 0 and 1). What must hold: grab() comes back (no hang), and any frame it
  // gives is the recorded one; then the end of the recording.
  int played = 0;
  RgbdFrame f;
  GrabResult r;
  const auto t0 = std::chrono::steady_clock::now();
  while ((r = s.grab(f)).ok) {
    ++played;
    int far = 0;
    for (std::uint16_t z : f.depth) far += z == 2000;
    EXPECT_EQ(far, 320) << "the Dummy device's row at 2 m, recorded and played";
    ASSERT_LE(played, recorded + 2) << "the recording does not end";
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
  if (played > 0) EXPECT_TRUE(r.end) << r.error;
  else EXPECT_NE(r.error.find("recording"), std::string::npos) << r.error;
  std::printf("recorded %d frames; played %d (%s)\n", recorded, played, r.ok ? "" : r.error.c_str());
  s.stop();
  std::remove(path.c_str());
  OpenNI2Source missing;
  EXPECT_THROW(missing.open("/no/such/recording.oni"), Error);
}

TEST(OpenNI2, DummyDeviceEndToEnd) {
  OpenNI2Source s;
  s.open("Dummy");
  EXPECT_FALSE(s.videoModes().empty());
  s.start();
  RgbdFrame f;
  for (int i = 0; i < 3; ++i) {
    const GrabResult r = s.grab(f);
    ASSERT_TRUE(r.ok) << r.error;
  }
  EXPECT_EQ(f.depth_intrinsics.width, 320);
  EXPECT_EQ(f.depth_intrinsics.height, 240);
  EXPECT_EQ(f.depth.size(), 320u * 240u);
  EXPECT_EQ(f.color.size(), 320u * 240u);
  EXPECT_EQ(f.depth_scale, 0.001) << "the Dummy device sends 1 mm units";
  // The Dummy driver draws one row at 2 m and a small moving bump around 1 m on
  // an empty (0) image.
  int far = 0, bump = 0, empty = 0, other = 0;
  std::size_t farPixel = 0;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    const std::uint16_t z = f.depth[i];
    if (z == 2000) {
      ++far;
      farPixel = i;
    } else if (z >= 900 && z <= 1100) {
      ++bump;
    } else if (z == 0) {
      ++empty;
    } else {
      ++other;
    }
  }
  EXPECT_EQ(far, 320) << "one full row at 2000 mm";
  EXPECT_GT(bump, 20);
  EXPECT_GT(empty, 70000);
  EXPECT_EQ(other, 0);
  const PointCloud c = frameToCloud(f, CloudOptions{});
  EXPECT_EQ(c.width, 320u);
  EXPECT_EQ(c.height, 240u);
  EXPECT_TRUE(c.hasColor());
  EXPECT_NEAR(c.points[farPixel].z(), 2.0f, 1e-6);
  EXPECT_EQ(countFinite(c), static_cast<std::size_t>(far + bump));
  s.stop();
  RgbdFrame g;
  EXPECT_FALSE(s.grab(g).ok) << "a stopped device is an error value, not a crash";
  OpenNI2Source missing;
  EXPECT_THROW(missing.open("no-such-device-uri"), Error);
}

}  // namespace
}  // namespace seamline
