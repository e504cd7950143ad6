// The OpenNI2 backend against Debian's libopenni2: its Dummy device and .oni
// recordings played by its OniFile driver (no hardware).
#include <gtest/gtest.h>

#include <OpenNI.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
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

OniStreamData colorStream(int width, int height, int frames) {
  OniStreamData s;
  s.kind = OniStreamData::Kind::Color;
  s.width = width;
  s.height = height;
  for (int k = 0; k < frames; ++k) {
    std::vector<std::uint8_t> c(static_cast<std::size_t>(width) * height * 3);
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<std::uint8_t>((i * 3 + k * 17) % 251);
    s.colorFrames.push_back(c);
    s.timestampsUs.push_back(1500 + 33333ull * k);
  }
  return s;
}

std::vector<std::uint8_t> bytesOf(const std::vector<Rgb>& color) {
  std::vector<std::uint8_t> out;
  for (const Rgb& c : color) out.insert(out.end(), {c.r, c.g, c.b});
  return out;
}

bool enumerated(const std::string& uri) {
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  for (int i = 0; i < list.getSize(); ++i)
    if (uri == list[i].getUri()) return true;
  return false;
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
  // What OpenNI2 enumerates, the Dummy device and the recording among it; the
  // list is exactly the rest (no sensor on a test machine: then it is empty, an
  // expectation of its own, not a loop that runs zero times).
  std::vector<std::string> expected;
  {
    openni::Array<openni::DeviceInfo> list;
    openni::OpenNI::enumerateDevices(&list);
    for (int i = 0; i < list.getSize(); ++i)
      if (list[i].getUri() != std::string("Dummy") && list[i].getUri() != path) expected.push_back(list[i].getUri());
  }
  OpenNI2Source lister;
  const auto devices = lister.listDevices();
  std::vector<std::string> listed;
  for (const auto& d : devices) listed.push_back(d.uri);
  EXPECT_EQ(listed, expected) << "every enumerated sensor, and neither the test device nor a recording";
  std::printf("[ listed   ] %zu connected OpenNI2 device(s)\n", listed.size());
  for (const auto& d : devices) {
    OpenNI2Source s;
    EXPECT_NO_THROW(s.open(d.uri)) << d.uri;
  }
  std::remove(path.c_str());
}

// The filter of the listing, on an enumeration with a sensor in it (none is
// plugged into a test machine): the sensors stay, in order, with their names;
// the test devices and recordings go.
TEST(OpenNI2, TheListingKeepsSensorsAndDropsTestDevicesAndRecordings) {
  const std::vector<DeviceInfo> enumerated = {{"Dummy", "OpenNI2 Dummy"}, {"1d27/0601@1/5", "PrimeSense PS1080"},
                                              {"/tmp/a.oni", "OniFile"},  {"/tmp/B.ONI", "OniFile"},
                                              {"PingPong", "Dummy"},      {"2bc5/0401@3/7", "Orbbec Astra"}};
  const auto kept = connectedOpenNI2Devices(enumerated);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].uri, "1d27/0601@1/5");
  EXPECT_EQ(kept[0].name, "PrimeSense PS1080");
  EXPECT_EQ(kept[1].uri, "2bc5/0401@3/7");
  EXPECT_TRUE(connectedOpenNI2Devices({}).empty());
}

// Depth and colour written as .oni play through Debian's OniFile driver frame by
// frame: every pixel and timestamp as recorded, the recorded field of view, then
// the end of the recording.
TEST(OpenNI2, OniRecordingPlaysEveryFrameAsRecorded) {
  const int frames = 4;
  const OniStreamData depth = depthStream(320, 240, frames), color = colorStream(320, 240, frames);
  const std::string path = tempOni("played");
  test::writeOni(path, {depth, color});
  OpenNI2Source s;
  s.open(path);
  ASSERT_EQ(s.videoModes().size(), 1u);
  EXPECT_EQ(s.videoModes().front(), (VideoMode{320, 240, 30})) << "the recorded stream's mode";
  s.start();
  RgbdFrame f;
  for (int k = 0; k < frames; ++k) {
    const GrabResult r = s.grab(f);
    ASSERT_TRUE(r.ok) << "frame " << k + 1 << ": " << r.error;
    EXPECT_TRUE(f.depth == depth.depthFrames[k]) << "depth of frame " << k + 1;
    ASSERT_EQ(f.color.size(), 320u * 240u) << "frame " << k + 1;
    EXPECT_TRUE(bytesOf(f.color) == color.colorFrames[k]) << "colour of frame " << k + 1;
    EXPECT_EQ(f.timestamp_us, depth.timestampsUs[k]);
    EXPECT_EQ(f.depth_scale, 0.001);
    EXPECT_NEAR(f.depth_intrinsics.fx, 160 / std::tan(depth.hfov / 2), 0.01) << "from the recorded field of view";
    EXPECT_NEAR(f.depth_intrinsics.fy, 120 / std::tan(depth.vfov / 2), 0.01);
  }
  const GrabResult end = s.grab(f);
  EXPECT_FALSE(end.ok);
  EXPECT_TRUE(end.end) << end.error;
  EXPECT_TRUE(s.grab(f).end) << "and it stays at its end";
  CloudOptions depthOnly;
  depthOnly.align_to_color = false;  // the recording has no depth-to-colour transform
  EXPECT_EQ(countFinite(frameToCloud(f, depthOnly)), 320u * 240u - 1) << "one hole per frame";
  std::remove(path.c_str());
}

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Debian's player reads on from the closed file in a busy loop once it has
// played the last frame; the backend's end of the recording stops that. CPU
// time, not wall time: the spinning thread takes 0.3-0.6 s of each second on
// the shared 2-core machine, an idle one about 0.006 s.
TEST(OpenNI2, TheEndOfARecordingLeavesNoBusyThread) {
  const std::string path = tempOni("idle");
  test::writeOni(path, {depthStream(32, 24, 3)});
  OpenNI2Source s;
  s.open(path);
  s.start();
  RgbdFrame f;
  while (s.grab(f).ok) {
  }
  const double before = processCpuSeconds();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_LT(processCpuSeconds() - before, 0.15) << "CPU seconds in the second after the end";
  std::remove(path.c_str());
}

// Five frames of the Dummy device's depth recorded with openni::Recorder into
// `path` (its 16zT codec); `recorded` gets the frames as read while recording.
void recordDummyDepth(const std::string& path, OniStreamData& recorded) {
  std::remove(path.c_str());
  ASSERT_EQ(openni::OpenNI::initialize(), openni::STATUS_OK);
  recorded.width = 320;
  recorded.height = 240;
  openni::Device dev;
  ASSERT_EQ(dev.open("Dummy"), openni::STATUS_OK);
  openni::VideoStream depth;
  ASSERT_EQ(depth.create(dev, openni::SENSOR_DEPTH), openni::STATUS_OK);
  openni::Recorder rec;
  ASSERT_EQ(rec.create(path.c_str()), openni::STATUS_OK);
  ASSERT_EQ(rec.attach(depth), openni::STATUS_OK);
  ASSERT_EQ(rec.start(), openni::STATUS_OK);  // before the stream: from its first frame on
  ASSERT_EQ(depth.start(), openni::STATUS_OK);
  openni::VideoStream* streams[] = {&depth};
  while (recorded.depthFrames.size() < 5) {
    int ready = -1;
    ASSERT_EQ(openni::OpenNI::waitForAnyStream(streams, 1, &ready, 2000), openni::STATUS_OK);
    openni::VideoFrameRef f;
    ASSERT_EQ(depth.readFrame(&f), openni::STATUS_OK);
    ASSERT_EQ(f.getDataSize(), 320 * 240 * 2);
    const auto* p = static_cast<const std::uint16_t*>(f.getData());
    recorded.depthFrames.emplace_back(p, p + 320 * 240);
    recorded.timestampsUs.push_back(f.getTimestamp());
  }
  rec.stop();
  depth.stop();
  // The Dummy driver's frame thread outlives stop() (docs/capture.md).
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  rec.destroy();
  depth.destroy();
  dev.close();
}

// Puts the cropping property (off) into a recording openni::Recorder made of
// the Dummy device, in place of a record of the same size the player ignores:
// the Dummy's list of supported modes ("xnSupportedMapOutputModes", one mode
// of 12 bytes, as large as XnCropping). The name keeps its length, padded with
// NULs; the player reads it as a C string. No offset in the file moves.
void addCroppingProperty(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::string name("xnSupportedMapOutputModes\0", 26);
  const std::size_t at = bytes.find(name);
  ASSERT_NE(at, std::string::npos) << "no list of modes in " << path;
  std::uint32_t size = 0;
  std::memcpy(&size, bytes.data() + at + name.size(), 4);
  ASSERT_EQ(size, 12u) << "the Dummy device has one mode";
  std::string cropping("xnCropping");
  cropping.resize(name.size(), '\0');
  bytes.replace(at, name.size(), cropping);
  bytes.replace(at + name.size() + 4, 12, std::string(12, '\0'));  // {bEnabled, x, y, width, height} = 0
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Recorded with openni::Recorder from the Dummy device, which has no cropping
// property: Debian's player drops every frame of it. The backend says so when it
// opens the file, at once. With the property put in, the same file plays every
// frame the Dummy device sent, decoded from OpenNI's 16zT codec pixel for pixel.
TEST(OpenNI2, DummyRecordingIsRefusedNamingTheMissingCroppingProperty) {
  const std::string path = tempOni("dummy");
  OniStreamData recorded;
  ASSERT_NO_FATAL_FAILURE(recordDummyDepth(path, recorded));
  OpenNI2Source s;
  try {
    s.open(path);
    FAIL() << "a recording Debian's player cannot play was opened";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("without the cropping property"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  ASSERT_NO_FATAL_FAILURE(addCroppingProperty(path));
  OpenNI2Source replay;
  replay.open(path);
  replay.start();
  RgbdFrame f;
  std::size_t played = 0, first = recorded.depthFrames.size();
  GrabResult r;
  while ((r = replay.grab(f)).ok && played < recorded.depthFrames.size()) {
    // The recorder's first frame is the first one read (it started before the
    // stream); the one after the last read may be in the file too, or the last not.
    if (played == 0)
      first =
          std::find(recorded.depthFrames.begin(), recorded.depthFrames.end(), f.depth) - recorded.depthFrames.begin();
    ASSERT_LT(first + played, recorded.depthFrames.size()) << "frame " << played + 1 << " is none the Dummy sent";
    EXPECT_TRUE(f.depth == recorded.depthFrames[first + played]) << "frame " << played + 1 << " out of order";
    EXPECT_TRUE(f.color.empty());
    ++played;
  }
  EXPECT_GE(played, 4u) << "of the 5 read while recording";
  EXPECT_TRUE(r.ok || r.end) << r.error;
  std::remove(path.c_str());
  OpenNI2Source missing;
  EXPECT_THROW(missing.open("/no/such/recording.oni"), Error);
}

// A player closed right after it opened waits 3 s for a thread that missed the
// close, then kills it (Debian's OniFile, 3 of 10 times): a refusal must not
// stall the user, so each must come back well before that 3 s. Not a speed
// limit: a refusal takes about 0.15 s.
TEST(OpenNI2, ARefusedRecordingComesBackWithoutThePlayersStall) {
  OniStreamData depth = depthStream(32, 24, 2);
  depth.croppingProperty = false;
  const std::string path = tempOni("stall");
  test::writeOni(path, {depth});
  for (int i = 0; i < 10; ++i) {  // without the backend's wait, 1 to 3 of them stall
    const auto t0 = std::chrono::steady_clock::now();
    OpenNI2Source s;
    EXPECT_THROW(s.open(path), Error);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2)) << "refusal " << i + 1;
  }
  std::remove(path.c_str());
}

// A colour stream recorded without the property cannot play either: depth plays
// alone (and a depth stream without it is refused as above).
TEST(OpenNI2, OniColourWithoutCroppingPropertyPlaysDepthAlone) {
  OniStreamData depth = depthStream(64, 48, 3), color = colorStream(64, 48, 3);
  color.croppingProperty = false;
  const std::string path = tempOni("colourless");
  test::writeOni(path, {depth, color});
  OpenNI2Source s;
  s.open(path);
  s.start();
  RgbdFrame f;
  for (int k = 0; k < 3; ++k) {
    const GrabResult r = s.grab(f);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(f.depth == depth.depthFrames[k]);
    EXPECT_TRUE(f.color.empty());
  }
  EXPECT_TRUE(s.grab(f).end);
  // Another file: OpenNI2 hands out the open device again for a path that is open.
  const std::string depthless = tempOni("depthless");
  depth.croppingProperty = false;
  test::writeOni(depthless, {depth});
  OpenNI2Source refused;
  EXPECT_THROW(refused.open(depthless), Error);
  std::remove(path.c_str());
  std::remove(depthless.c_str());
}

}  // namespace
}  // namespace seamline
