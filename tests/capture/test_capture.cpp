#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "capture/capture_source.h"
#include "capture/capture_worker.h"
#include "capture/frame_pacer.h"
#include "capture/frame_processing.h"
#include "capture/openni2/openni2_source.h"
#include "capture/playback/recording.h"
#include "capture/sim/sim_source.h"
#include "capture/sim_recording.h"
#include "core/cloud_io.h"
#include "core/errors.h"

namespace seamline {
namespace {

using namespace capture;

Intrinsics vga() { return Intrinsics{640, 480, 525.0, 525.0, 319.5, 239.5}; }

RgbdFrame flatFrame(double z, const Intrinsics& k) {
  RgbdFrame f;
  f.depth_intrinsics = f.color_intrinsics = k;
  f.depth_scale = 0.001;
  f.depth.assign(static_cast<std::size_t>(k.width) * k.height, static_cast<std::uint16_t>(std::lround(z / 0.001)));
  return f;
}

TEST(FrameProcessing, DeprojectionByHand) {
  const Eigen::Vector3d p = deproject(vga(), 419.5, 139.5, 1.05);
  // X = D (u - cx) / fx = 1.05 * 100 / 525, Y = 1.05 * -100 / 525, Z = D.
  EXPECT_NEAR(p.x(), 0.2, 1e-12);
  EXPECT_NEAR(p.y(), -0.2, 1e-12);
  EXPECT_DOUBLE_EQ(p.z(), 1.05);
}

TEST(FrameProcessing, AlignmentWithIdentityIsTheDepthItself) {
  RgbdFrame f = flatFrame(0.8, vga());
  f.depth[1234] = 0;
  f.depth[5000] = 912;
  EXPECT_EQ(alignDepthToColor(f), f.depth);
}

TEST(FrameProcessing, AlignmentShiftsByTheBaseline) {
  // Colour camera 5 cm to the right of the depth camera: a wall at 1.05 m moves
  // fx * 0.05 / 1.05 = 25 px to the left in the colour image.
  RgbdFrame f = flatFrame(1.05, vga());
  f.depth_to_color.translation() = Eigen::Vector3d(-0.05, 0, 0);
  for (std::size_t i = 0; i < f.depth.size(); ++i) f.depth[i] = (i % 640 == 300) ? 1050 : 0;  // one column
  const auto a = alignDepthToColor(f);
  EXPECT_EQ(a[240 * 640 + 275], 1050);
  EXPECT_EQ(a[240 * 640 + 300], 0);
  // A colour camera of twice the resolution and focal length, centre (639, 479):
  // depth pixel (u, v) lands at (2u, 2v).
  RgbdFrame g = flatFrame(1.0, vga());
  g.color_intrinsics = Intrinsics{1280, 960, 1050.0, 1050.0, 639.0, 479.0};
  for (std::size_t i = 0; i < g.depth.size(); ++i) g.depth[i] = (i == 100 * 640 + 200) ? 1000 : 0;
  const auto b = alignDepthToColor(g);
  int hits = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i]) {
      ++hits;
      EXPECT_EQ(i % 1280, 400u);
      EXPECT_EQ(i / 1280, 200u);
    }
  EXPECT_EQ(hits, 1);
}

TEST(FrameProcessing, NearestDepthWinsAndClipDistanceDrops) {
  RgbdFrame f = flatFrame(1.0, vga());
  f.depth[240 * 640 + 320] = 500;
  const PointCloud c = frameToCloud(f, CloudOptions{true, 0.7});
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_FALSE(isFinite(c.points[0])) << "beyond the clipping distance";
  EXPECT_TRUE(isFinite(c.points[240 * 640 + 320]));
  EXPECT_NEAR(c.points[240 * 640 + 320].z(), 0.5f, 1e-6);
}

TEST(FrameProcessing, MedianPerPixel) {
  std::vector<RgbdFrame> frames(3, flatFrame(1.0, Intrinsics{4, 1, 2, 2, 1.5, 0}));
  frames[0].depth = {1000, 0, 7, 0};
  frames[1].depth = {1010, 0, 9, 5};
  frames[2].depth = {990, 3, 8, 0};
  const RgbdFrame m = medianFrame(frames);
  EXPECT_EQ(m.depth[0], 1000);
  EXPECT_EQ(m.depth[1], 0) << "seen in 1 of 3 frames: a flicker";
  EXPECT_EQ(m.depth[2], 8);
  EXPECT_EQ(m.depth[3], 0);
  EXPECT_THROW(parseMergeMode("mean"), Error);
}

TEST(SimSource, DeterministicPerSeedNewNoisePerFrame) {
  SimParams p;
  p.width = 160;
  p.height = 120;
  SimSource a(p), b(p);
  a.open("tjoint");
  b.open("tjoint");
  a.start();
  b.start();
  RgbdFrame fa1, fa2, fb1;
  ASSERT_TRUE(a.grab(fa1).ok);
  ASSERT_TRUE(a.grab(fa2).ok);
  ASSERT_TRUE(b.grab(fb1).ok);
  EXPECT_EQ(fa1.depth, fb1.depth);
  EXPECT_NE(fa1.depth, fa2.depth);
  EXPECT_THROW(a.open("teapot"), Error);
}

TEST(SimSource, TemporalMedianLowersNoiseByTheExpectedFactor) {
  // A flat table seen from above; D435 noise (0.5 mm units) at 0.75 m: about 2 mm.
  SimParams p;
  p.sensor = SensorKind::D435;
  p.width = 320;
  p.height = 240;
  p.flying_pixel_rate = 0;
  p.outlier_rate = 0;
  p.elevation_deg = 89;
  p.seed = 40;
  p.focal_px = 231;  // the same camera for the noisy and the ideal render
  SimParams ideal = p;
  ideal.sensor = SensorKind::Ideal;
  SimSource truthSource(ideal), noisy(p);
  truthSource.open("box");
  noisy.open("box");
  truthSource.start();
  noisy.start();
  RgbdFrame truth;
  ASSERT_TRUE(truthSource.grab(truth).ok);
  const int N = 9;
  std::vector<RgbdFrame> frames(N);
  for (auto& f : frames) ASSERT_TRUE(noisy.grab(f).ok);
  auto sigma = [&](const RgbdFrame& f) {
    double s2 = 0;
    int n = 0;
    for (std::size_t i = 0; i < f.depth.size(); ++i) {
      if (!f.depth[i] || !truth.depth[i]) continue;
      const double d = f.depth[i] * f.depth_scale - truth.depth[i] * truth.depth_scale;
      s2 += d * d;
      ++n;
    }
    return std::sqrt(s2 / n);
  };
  const double single = sigma(frames[0]);
  const double merged = sigma(medianFrame(frames));
  // The median of N Gaussian samples has sigma sqrt(pi / (2 N)) times theirs.
  const double expected = std::sqrt(M_PI / (2.0 * N));
  EXPECT_GT(single, 0.0015);
  EXPECT_NEAR(merged / single, expected, 0.15 * expected) << "single " << single << " merged " << merged;
}

TEST(Playback, RecordThenPlayBackGivesTheSameFramesAndCloud) {
  const std::string dir = ::testing::TempDir() + "/seamline-recording";
  seamline::testing::SimRecording r;
  r.scene = "corner";
  r.width = 200;
  r.height = 150;
  const std::vector<RgbdFrame> original = seamline::testing::recordSim(dir, r);
  ASSERT_EQ(original.size(), 3u);
  PlaybackSource play(dir);
  play.open("");
  play.start();
  std::vector<RgbdFrame> back(3);
  for (auto& f : back) ASSERT_TRUE(play.grab(f).ok);
  RgbdFrame extra;
  const GrabResult end = play.grab(extra);
  EXPECT_FALSE(end.ok);
  EXPECT_NE(end.error.find("end of the recording"), std::string::npos);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].depth, original[i].depth);
    ASSERT_EQ(back[i].color.size(), original[i].color.size());
    EXPECT_EQ(back[i].color[777].g, original[i].color[777].g);
    EXPECT_NEAR(back[i].depth_intrinsics.fx, original[i].depth_intrinsics.fx, 1e-9);
    EXPECT_EQ(back[i].depth_scale, original[i].depth_scale);
  }
  const PointCloud a = mergeFrames(original, MergeMode::Median, CloudOptions{});
  const PointCloud b = mergeFrames(back, MergeMode::Median, CloudOptions{});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!isFinite(a.points[i])) continue;
    ASSERT_EQ(a.points[i], b.points[i]);
  }
  const PointCloud cat = mergeFrames(original, MergeMode::Concat, CloudOptions{});
  EXPECT_EQ(cat.height, 1u);
  EXPECT_GT(cat.size(), a.size());
}

// A recording's mode is its recorded rate, not a fixed 30 fps.
TEST(Playback, TheModeIsTheRecordedRate) {
  const std::string dir = ::testing::TempDir() + "/seamline-recording-10fps";
  seamline::testing::SimRecording r;
  r.frames = 4;
  r.first_us = 5000000;
  r.step_us = 100000;  // 10 fps
  ASSERT_EQ(seamline::testing::recordSim(dir, r).size(), 4u);
  PlaybackSource play(dir);
  play.open("");
  ASSERT_EQ(play.videoModes().size(), 1u);
  EXPECT_EQ(play.videoModes()[0], (VideoMode{64, 48, 10}));
  EXPECT_TRUE(play.replaysRecordedTime());
  EXPECT_FALSE(SimSource(SimParams{}).replaysRecordedTime());  // a live source: its own clock
}

// The due times of a recording follow its timestamps; of anything else, the period.
TEST(FramePacer, ARecordingPlaysAtItsTimestampsAndOthersAtThePeriod) {
  using std::chrono::microseconds;
  using std::chrono::milliseconds;
  const auto t0 = FramePacer::Clock::now();
  FramePacer recorded(microseconds(33333), true);
  // Frames 100 ms, then 250 ms apart, each read at once: due at +0, +100, +350 ms.
  EXPECT_EQ(recorded.due(7000000, t0), t0);
  EXPECT_EQ(recorded.due(7100000, t0), t0 + milliseconds(100));
  EXPECT_EQ(recorded.due(7350000, t0), t0 + milliseconds(350));
  // A timestamp that does not increase takes the period; a pause is capped.
  EXPECT_EQ(recorded.due(7350000, t0), t0 + milliseconds(350) + microseconds(33333));
  EXPECT_EQ(recorded.due(99000000, t0), t0 + milliseconds(350) + microseconds(33333) + FramePacer::kMaxStep);
  // Late (reading took longer than the step): due now, no rush to catch up.
  const auto late = t0 + std::chrono::seconds(10);
  EXPECT_EQ(recorded.due(99100000, late), late);
  EXPECT_EQ(recorded.due(99200000, late), late + milliseconds(100));
  recorded.restart();
  EXPECT_EQ(recorded.due(1000, t0), t0);

  FramePacer live(microseconds(33333), false);  // the simulator: its timestamps are ignored
  EXPECT_EQ(live.due(0, t0), t0);
  EXPECT_EQ(live.due(500000, t0), t0 + microseconds(33333));
}

TEST(Playback, MissingOrBrokenRecordingsAreErrors) {
  PlaybackSource none(::testing::TempDir() + "/no-such-recording");
  EXPECT_THROW(none.open(""), Error);
  EXPECT_THROW(PlaybackSource("").open(""), Error);
}

// An index that yaml-cpp reads but is no mapping, or whose depth_to_color is
// not numbers: yaml-cpp's own exceptions (BadSubscript, BadConversion) escaped
// open() and ended the program (found by fuzz_recording).
TEST(Playback, AnIntrinsicsFileOfTheWrongShapeIsAnError) {
  const std::string dir = ::testing::TempDir() + "/seamline-bad-intrinsics";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/associations.txt") << "0.0 - depth/000000.png\n";
  const std::string k = "{width: 4, height: 3, fx: 5, fy: 5, cx: 2, cy: 1.5}";
  const std::pair<std::string, std::string> cases[] = {
      {"color:seamline re:# se/", "not a YAML mapping"},  // the fuzzer's input: one scalar
      {"- depth\n- color\n", "not a YAML mapping"},
      {"depth: " + k +
           "\ndepth_scale: 0.001\ndepth_to_color: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, x]]\n",
       "depth_to_color must be 4 rows of 4 numbers"},
      {"depth: " + k + "\ndepth_scale: 0.001\ndepth_to_color: [a, b, c, d]\n", "depth_to_color must be 4 rows"},
  };
  for (const auto& [yaml, message] : cases) {
    SCOPED_TRACE(yaml);
    std::ofstream(dir + "/intrinsics.yaml", std::ios::trunc) << yaml;
    PlaybackSource play(dir);
    try {
      play.open("");
      ADD_FAILURE() << "opened";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(Playback, AMissingFrameIsAnErrorNamingItNotTheEnd) {
  const std::string dir = ::testing::TempDir() + "/seamline-broken-recording";
  ASSERT_EQ(seamline::testing::recordSim(dir, {}).size(), 3u);
  ASSERT_EQ(std::remove((dir + "/depth/000001.png").c_str()), 0);
  std::ofstream(dir + "/rgb/000002.png") << "not a png";
  PlaybackSource play(dir);
  play.open("");
  play.start();
  RgbdFrame f;
  EXPECT_TRUE(play.grab(f).ok);
  GrabResult r = play.grab(f);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.end) << "a missing frame is not the end of the recording";
  EXPECT_NE(r.error.find("frame 2 of 3"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("depth/000001.png' is missing"), std::string::npos) << r.error;
  r = play.grab(f);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.end);
  EXPECT_NE(r.error.find("rgb/000002.png"), std::string::npos) << r.error;
  r = play.grab(f);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.end);
}

TEST(CaptureWorker, LivePreviewStartsStopsAndRestarts) {
  auto source = std::make_unique<OpenNI2Source>();
  source->open("Dummy");
  std::atomic<int> frames{0}, errors{0};
  CaptureWorker w(
      std::move(source), [&](const RgbdFrame& f) { frames += f.depth.empty() ? 0 : 1; },
      [&](const std::string&) { ++errors; });
  w.start();
  for (int i = 0; i < 200 && frames < 3; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  w.stop();
  EXPECT_GE(frames.load(), 3);
  const int before = frames;
  w.start();
  for (int i = 0; i < 200 && frames < before + 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  w.stop();
  w.stop();
  EXPECT_GE(frames.load(), before + 2);
  EXPECT_EQ(errors.load(), 0);
}

TEST(CaptureWorker, AFailingSourceIsReportedOnce) {
  const std::string dir = ::testing::TempDir() + "/seamline-short-recording";
  seamline::testing::SimRecording r;
  r.frames = 2;
  ASSERT_EQ(seamline::testing::recordSim(dir, r).size(), 2u);
  auto play = std::make_unique<PlaybackSource>(dir);
  play->open("");
  std::atomic<int> frames{0}, errors{0};
  std::string message;
  CaptureWorker w(
      std::move(play), [&](const RgbdFrame&) { ++frames; },
      [&](const std::string& e) {
        message = e;
        ++errors;
      });
  w.start();
  for (int i = 0; i < 300 && w.running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  w.stop();
  EXPECT_EQ(frames.load(), 2);
  EXPECT_EQ(errors.load(), 1);
  EXPECT_NE(message.find("end of the recording"), std::string::npos);
}

TEST(CaptureSource, FactoryErrors) {
  EXPECT_THROW(makeCaptureSource("kinect2", CaptureOptions{}), Error);
  const auto backends = availableBackends();
  const bool realsense = std::find(backends.begin(), backends.end(), "realsense") != backends.end();
  // What the library was built with, seen from here (its compile definition is
  // its own): the factory and the list of backends must agree.
  EXPECT_EQ(realsense, SEAMLINE_TEST_HAVE_REALSENSE != 0);
  if (realsense) {
    EXPECT_EQ(makeCaptureSource("realsense", CaptureOptions{})->backend(), "realsense");
  } else {
    try {
      makeCaptureSource("realsense", CaptureOptions{});
      FAIL() << "a build without librealsense2 made a RealSense source";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("no RealSense support"), std::string::npos);
    }
  }
  for (const auto& b : backends) EXPECT_EQ(makeCaptureSource(b, CaptureOptions{})->backend(), b);
}

TEST(FrameProcessing, BuffersThatDoNotMatchTheirIntrinsicsAreErrorsNotOverreads) {
  // Registered depth (OpenNI2): the device's depth image keeps its own size while
  // the colour image is larger. Intrinsics of the colour size would read past it.
  RgbdFrame f = flatFrame(1.0, Intrinsics{320, 240, 262.5, 262.5, 159.5, 119.5});
  f.color_intrinsics = vga();
  f.color.assign(640 * 480, Rgb{1, 2, 3});
  RgbdFrame wrong = f;
  wrong.depth_intrinsics = wrong.color_intrinsics;
  EXPECT_THROW(alignDepthToColor(wrong), Error);
  EXPECT_THROW(frameToCloud(wrong, CloudOptions{}), Error);
  EXPECT_THROW(medianFrame({wrong}), Error);
  RgbdFrame shortColour = f;
  shortColour.color.resize(100);
  EXPECT_THROW(frameToCloud(shortColour, CloudOptions{}), Error);
}

TEST(FrameProcessing, RegisteredDepthAtHalfTheColourSize) {
  // The intrinsics the OpenNI2 backend gives registered depth: the colour camera's
  // scaled to the depth image. Then alignment (identity extrinsics) fills the
  // colour image at twice the depth's pixel positions.
  const Intrinsics k = registeredDepthIntrinsics(vga(), 320, 240);
  EXPECT_EQ(k.width, 320);
  EXPECT_EQ(k.height, 240);
  EXPECT_DOUBLE_EQ(k.fx, 262.5);
  EXPECT_DOUBLE_EQ(k.cx, 159.5);
  EXPECT_DOUBLE_EQ(k.cy, 119.5);
  RgbdFrame f = flatFrame(1.0, k);
  f.color_intrinsics = vga();
  f.color.assign(640 * 480, Rgb{9, 9, 9});
  for (std::size_t i = 0; i < f.depth.size(); ++i) f.depth[i] = (i == 60 * 320 + 100) ? 1000 : 0;
  const auto a = alignDepthToColor(f);
  ASSERT_EQ(a.size(), 640u * 480u);
  int hits = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i]) {
      ++hits;
      EXPECT_NEAR(double(i % 640), 200.5, 0.5 + 1e-9);
      EXPECT_NEAR(double(i / 640), 120.5, 0.5 + 1e-9);
    }
  EXPECT_EQ(hits, 1);
  const PointCloud c = frameToCloud(f, CloudOptions{});
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(countFinite(c), 1u);
}

TEST(VideoModes, SimulatorChangesItsSizeAndKeepsItsFieldOfView) {
  SimParams p;
  p.width = 64;
  p.height = 48;
  p.focal_px = 52.5;
  SimSource s(p);
  s.open("box");
  const auto modes = s.videoModes();
  ASSERT_GE(modes.size(), 2u);
  EXPECT_EQ(modes.front(), (VideoMode{64, 48, 30})) << "the configured size first";
  s.setVideoMode(VideoMode{320, 240, 30});
  s.start();
  RgbdFrame f;
  ASSERT_TRUE(s.grab(f).ok);
  EXPECT_EQ(f.depth_intrinsics.width, 320);
  EXPECT_EQ(f.depth_intrinsics.height, 240);
  EXPECT_DOUBLE_EQ(f.depth_intrinsics.fx, 52.5 * 5) << "a configured focal length scales with the width";
  try {
    s.setVideoMode(VideoMode{1000, 10, 30});
    FAIL() << "a size the simulator does not offer was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no video mode 1000x10 at 30 fps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("640x480 at 30 fps"), std::string::npos) << "names the modes there are";
  }
}

TEST(VideoModes, OneModeBackendsTakeOnlyTheirOwn) {
  const std::string dir = ::testing::TempDir() + "/seamline-mode-recording";
  seamline::testing::SimRecording r;
  r.width = 32;
  r.height = 24;
  r.frames = 1;
  ASSERT_EQ(seamline::testing::recordSim(dir, r).size(), 1u);
  PlaybackSource play(dir);
  play.open("");
  EXPECT_NO_THROW(play.setVideoMode(VideoMode{32, 24, 30}));
  EXPECT_THROW(play.setVideoMode(VideoMode{64, 48, 30}), Error);
}

TEST(VideoModes, OpenNI2DummyDeviceOffersItsModeAndRefusesOthers) {
  OpenNI2Source s;
  EXPECT_THROW(s.setVideoMode(VideoMode{320, 240, 30}), Error) << "not open yet";
  s.open("Dummy");
  const auto modes = s.videoModes();
  ASSERT_EQ(modes.size(), 1u) << "Debian's Dummy driver has one depth mode";
  EXPECT_EQ(modes.front(), (VideoMode{320, 240, 30}));
  EXPECT_NO_THROW(s.setVideoMode(modes.front()));
  try {
    s.setVideoMode(VideoMode{640, 480, 30});
    FAIL() << "a mode the device does not have was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("320x240 at 30 fps"), std::string::npos) << e.what();
  }
  s.start();
  RgbdFrame f;
  ASSERT_TRUE(s.grab(f).ok);
  EXPECT_EQ(f.depth_intrinsics.width, 320);
  EXPECT_THROW(s.setVideoMode(modes.front()), Error) << "the streams run: too late";
}

}  // namespace
}  // namespace seamline
