// Colour-marked seams against the simulator's true marker centreline (issue 3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/cloud_io.h"
#include "core/errors.h"
#include "seam/color_mask.h"
#include "seam/path_file.h"
#include "seam/seam_pipeline.h"
#include "seam/smoothing_spline.h"
#include "sim/scenes.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

namespace seamline {
namespace {

SeamParams row(const std::string& colour) {
  SeamParams p;
  if (colour == "red") {
    p.hue = {160, 180};
    p.sat = {100, 255};
  }
  if (colour == "green") {
    p.hue = {30, 50};
    p.sat = {80, 255};
  }
  if (colour == "blue") {
    p.hue = {110, 120};
    p.sat = {110, 255};
  }
  return p;
}

using testing::distanceToPolyline;

struct PathScore {
  double rmse_mm = 0, start_mm = 0, end_mm = 0;
  bool folds = false;
};

PathScore score(const std::vector<OrientedPoint>& path, const std::vector<Eigen::Vector3d>& truth) {
  PathScore s;
  double sum2 = 0;
  for (const auto& p : path) sum2 += std::pow(distanceToPolyline(p.position, truth), 2);
  s.rmse_mm = std::sqrt(sum2 / path.size()) * 1000;
  // Ends in either direction.
  const double a = (path.front().position - truth.front()).norm() + (path.back().position - truth.back()).norm();
  const double b = (path.front().position - truth.back()).norm() + (path.back().position - truth.front()).norm();
  s.start_mm =
      1000 * (a < b ? (path.front().position - truth.front()).norm() : (path.front().position - truth.back()).norm());
  s.end_mm =
      1000 * (a < b ? (path.back().position - truth.back()).norm() : (path.back().position - truth.front()).norm());
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].tangent.dot(path[i - 1].tangent) < 0.5) s.folds = true;
    if ((path[i].position - path[i - 1].position).dot(path[i - 1].tangent) <= 0) s.folds = true;
  }
  return s;
}

sim::SimOutput marked(const std::string& scene, const std::string& colour, std::uint64_t seed, double azimuth = 0,
                      bool outliers = true) {
  SimParams sp;
  if (!outliers) sp.outlier_rate = sp.flying_pixel_rate = 0;
  sp.sensor = SensorKind::D435;
  sp.distance = 0.3;
  sp.elevation_deg = 70;
  sp.azimuth_deg = azimuth;
  sp.marker = *parseEnum<MarkerColour>(colour);
  sp.seed = seed;
  return sim::simulate(scene, sp);
}

// Every masked point lies on the marker (within its half width and the noise), and
// there are enough of them.
void expectMaskOnMarker(const sim::SimOutput& s, const std::vector<std::uint8_t>& mask) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) {
      ++n;
      EXPECT_LT(distanceToPolyline(s.cloud.points[i].cast<double>(), s.truth.paths[0]), 0.004);
    }
  EXPECT_GT(n, 500u);
}

// The thresholds are OpenCV's (the thesis used cv::cvtColor and cv::inRange): our
// conversion must give its numbers for every one of the 2^24 colours.
cv::Mat allColoursHsv() {
  cv::Mat rgb(4096, 4096, CV_8UC3);
  for (int i = 0; i < (1 << 24); ++i)
    rgb.at<cv::Vec3b>(i >> 12, i & 4095) = cv::Vec3b(std::uint8_t(i >> 16), std::uint8_t(i >> 8), std::uint8_t(i));
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  return hsv;
}

TEST(ColourMask, HsvLikeOpenCv) {
  const cv::Mat hsv = allColoursHsv();
  int wrongH = 0, wrongS = 0, wrongV = 0, firstWrong = -1;
  for (int i = 0; i < (1 << 24); ++i) {
    int h, s, v;
    seam::rgbToHsv(Rgb{std::uint8_t(i >> 16), std::uint8_t(i >> 8), std::uint8_t(i)}, h, s, v);
    const cv::Vec3b ref = hsv.at<cv::Vec3b>(i >> 12, i & 4095);
    wrongH += h != ref[0];
    wrongS += s != ref[1];
    wrongV += v != ref[2];
    if (firstWrong < 0 && (h != ref[0] || s != ref[1] || v != ref[2])) firstWrong = i;
  }
  EXPECT_EQ(wrongH, 0) << "first differing colour 0x" << std::hex << firstWrong;
  EXPECT_EQ(wrongS, 0);
  EXPECT_EQ(wrongV, 0);
}

TEST(ColourMask, MatchesLikeOpenCvThresholdsForEveryColour) {
  const cv::Mat hsv = allColoursHsv();
  SeamParams wrap;
  wrap.hue = {170, 10};
  wrap.sat = {50, 255};
  wrap.val = {40, 250};
  for (const SeamParams& p : {row("red"), row("green"), row("blue"), wrap}) {
    int wrong = 0;
    for (int i = 0; i < (1 << 24); ++i) {
      const cv::Vec3b ref = hsv.at<cv::Vec3b>(i >> 12, i & 4095);
      const int h = ref[0], s = ref[1], v = ref[2];
      // The hue rule of docs/colour-seams.md: 180 is 0 again, LO > HI wraps.
      const bool hueIn = p.hue.min <= p.hue.max
                             ? (h >= p.hue.min && h <= p.hue.max) || (p.hue.max >= 180 && h <= p.hue.max - 180)
                             : (h >= p.hue.min || h <= p.hue.max);
      const bool expected = hueIn && s >= p.sat.min && s <= p.sat.max && v >= p.val.min && v <= p.val.max;
      wrong += seam::colourMatches(Rgb{std::uint8_t(i >> 16), std::uint8_t(i >> 8), std::uint8_t(i)}, p) != expected;
    }
    EXPECT_EQ(wrong, 0) << "hue " << p.hue.min << ":" << p.hue.max;
  }
}

TEST(ColourMask, TheThesisRowsSegmentTheirMarkerOnlyOnDarkSteel) {
  const std::vector<std::string> colours{"red", "green", "blue"};
  for (const auto& marker : colours)
    for (const auto& limits : colours)
      for (double shade : {0.35, 0.6, 1.0}) {
        const Rgb a = sim::markerAlbedo(*parseEnum<MarkerColour>(marker));
        const Rgb c{static_cast<std::uint8_t>(a.r * shade), static_cast<std::uint8_t>(a.g * shade),
                    static_cast<std::uint8_t>(a.b * shade)};
        EXPECT_EQ(seam::colourMatches(c, row(limits)), marker == limits) << marker << " with the " << limits << " row";
      }
  for (const auto& limits : colours) {
    EXPECT_FALSE(seam::colourMatches(Rgb{48, 50, 55}, row(limits))) << "dark steel";
    EXPECT_FALSE(seam::colourMatches(Rgb{150, 140, 120}, row(limits))) << "the table";
    EXPECT_FALSE(seam::colourMatches(sim::markerAlbedo(MarkerColour::Gold), row(limits))) << "gold";
  }
  // In a whole frame: only marker points (random-depth outliers off: they keep
  // their colour but not their place).
  const sim::SimOutput s = marked("butt", "blue", 3, 0, false);
  const auto mask = seam::colourMask(s.cloud, row("blue"));
  expectMaskOnMarker(s, mask);
  EXPECT_TRUE(seam::colourMask(s.cloud, row("red")) == std::vector<std::uint8_t>(mask.size(), 0));
}

TEST(ColourMask, RgbChannelLimits) {
  SeamParams p;
  p.color_space = ColorSpace::Rgb;
  p.red = {150, 255};
  p.green = {0, 90};
  p.blue = {0, 90};
  EXPECT_TRUE(seam::colourMatches(sim::markerAlbedo(MarkerColour::Red), p));
  EXPECT_FALSE(seam::colourMatches(sim::markerAlbedo(MarkerColour::Blue), p));
  EXPECT_FALSE(seam::colourMatches(Rgb{48, 50, 55}, p));
  const sim::SimOutput s = marked("butt", "red", 6, 0, false);
  const auto mask = seam::colourMask(s.cloud, p);
  expectMaskOnMarker(s, mask);
}

TEST(ColourMask, HueWrapsAroundRed) {
  SeamParams p;
  p.hue = {170, 10};
  p.sat = {50, 255};
  EXPECT_TRUE(seam::colourMatches(Rgb{220, 40, 30}, p));  // hue ~ 2
  EXPECT_TRUE(seam::colourMatches(Rgb{220, 30, 60}, p));  // hue ~ 175
  EXPECT_FALSE(seam::colourMatches(Rgb{40, 200, 40}, p));
}

// "Pick colour": the ranges centred on a picked colour take that colour and its
// shades, not the colours beside it; a hue near red wraps.
TEST(ColourMask, RangesAroundAPickedColour) {
  const Rgb green{40, 200, 60}, darker{25, 130, 40}, yellow{220, 220, 40};
  const SeamParams p = seam::rangesAround(green, SeamParams{});
  EXPECT_LE(p.hue.min, p.hue.max);
  EXPECT_TRUE(seam::colourMatches(green, p));
  EXPECT_TRUE(seam::colourMatches(darker, p));
  EXPECT_FALSE(seam::colourMatches(yellow, p));
  const Rgb red{210, 30, 35};
  const SeamParams q = seam::rangesAround(red, SeamParams{});
  EXPECT_GT(q.hue.min, q.hue.max) << "a hue at red wraps: " << q.hue.min << ":" << q.hue.max;
  EXPECT_TRUE(seam::colourMatches(red, q));
  EXPECT_TRUE(seam::colourMatches(Rgb{200, 35, 20}, q));  // the other side of hue 0
  EXPECT_FALSE(seam::colourMatches(green, q));
  SeamParams rgb;
  rgb.color_space = ColorSpace::Rgb;
  const SeamParams r = seam::rangesAround(Rgb{100, 20, 250}, rgb);
  EXPECT_EQ(r.red.min, 60);
  EXPECT_EQ(r.red.max, 140);
  EXPECT_EQ(r.blue.max, 255);
  EXPECT_EQ(r.green.min, 0);
}

TEST(ColourMask, ColourAroundIsTheMedianOfTheNeighbourhood) {
  PointCloud c;
  c.width = 5;
  c.height = 5;
  c.points.assign(25, Eigen::Vector3f(0, 0, 1));
  c.colors.assign(25, Rgb{10, 200, 30});
  c.colors[12] = Rgb{255, 255, 255};  // a specular pixel where the operator clicked
  c.points[13] = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  c.colors[13] = Rgb{0, 0, 0};
  const Rgb m = seam::colourAround(c, 12, 1);
  EXPECT_EQ(m.r, 10);
  EXPECT_EQ(m.g, 200);
  EXPECT_EQ(m.b, 30);
  PointCloud flat = c;
  flat.width = 25;
  flat.height = 1;
  EXPECT_EQ(seam::colourAround(flat, 12, 0).r, 255);
}

TEST(SeamAccuracy, StraightButtTiltedThreeDegrees) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const sim::SimOutput s = marked("butt", "red", seed);
    const seam::SeamResult r = seam::extractSeam(s.cloud, row("red"));
    const PathScore sc = score(r.path, s.truth.paths[0]);
    SCOPED_TRACE("seed " + std::to_string(seed) + ": rmse " + std::to_string(sc.rmse_mm) + " mm, ends " +
                 std::to_string(sc.start_mm) + " / " + std::to_string(sc.end_mm) + " mm");
    EXPECT_EQ(r.path.size(), 100u);
    EXPECT_LE(sc.rmse_mm, 0.2);
    EXPECT_LE(sc.start_mm, 3.0);
    EXPECT_LE(sc.end_mm, 3.0);
    EXPECT_FALSE(sc.folds);
    for (const auto& p : r.path) {
      EXPECT_NEAR(p.tangent.norm(), 1.0, 1e-9);
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-9);
      EXPECT_NEAR(p.normal.dot(p.tangent), 0.0, 1e-9);
    }
  }
}

// Path RMSE, both ends and no folding back, for a marked scene over seeds.
void expectPath(const std::string& scene, const std::string& colour, std::vector<std::uint64_t> seeds, double rmse_mm) {
  for (std::uint64_t seed : seeds) {
    const sim::SimOutput s = marked(scene, colour, seed);
    const seam::SeamResult r = seam::extractSeam(s.cloud, row(colour));
    const PathScore sc = score(r.path, s.truth.paths[0]);
    SCOPED_TRACE(scene + " " + colour + " seed " + std::to_string(seed) + ": rmse " + std::to_string(sc.rmse_mm) +
                 " mm, ends " + std::to_string(sc.start_mm) + " / " + std::to_string(sc.end_mm) + " mm");
    EXPECT_LE(sc.rmse_mm, rmse_mm);
    EXPECT_LE(sc.start_mm, 3.0);
    EXPECT_LE(sc.end_mm, 3.0);
    EXPECT_FALSE(sc.folds);
  }
}

TEST(SeamAccuracy, UShapedPathThatTurnsBack) {
  expectPath("usweep", "green", {7}, 0.3);
  expectPath("usweep", "blue", {7}, 0.3);
}

TEST(SeamAccuracy, CurvedSeamOnATube) {
  expectPath("tube", "red", {8, 9}, 0.3);
  // The normal is the tube's: radial from its axis, within 5 degrees.
  const sim::SimOutput s = marked("tube", "red", 8);
  const seam::SeamResult r = seam::extractSeam(s.cloud, row("red"));
  const Eigen::Vector3d a0 = s.camera.toCamera({-0.15, 0, 0.05}), a1 = s.camera.toCamera({0.15, 0, 0.05});
  const Eigen::Vector3d axis = (a1 - a0).normalized();
  for (const auto& p : r.path) {
    Eigen::Vector3d radial = p.position - a0;
    radial = (radial - radial.dot(axis) * axis).normalized();
    EXPECT_LT(std::acos(std::min(1.0, p.normal.dot(radial))) * 180 / M_PI, 5.0);
  }
}

TEST(SeamAccuracy, ClosedLoop) {
  for (std::uint64_t seed : {12u, 13u}) {
    const sim::SimOutput s = marked("loop", "blue", seed);
    const seam::SeamResult r = seam::extractSeam(s.cloud, row("blue"));
    const PathScore sc = score(r.path, s.truth.paths[0]);
    double length = 0;
    for (std::size_t i = 1; i < r.path.size(); ++i) length += (r.path[i].position - r.path[i - 1].position).norm();
    SCOPED_TRACE("seed " + std::to_string(seed) + ": rmse " + std::to_string(sc.rmse_mm) + " mm, length " +
                 std::to_string(length * 1000) + " mm");
    EXPECT_TRUE(r.closed);
    EXPECT_LE(sc.rmse_mm, 0.3);
    EXPECT_NEAR(length, 2 * M_PI * 0.05, 0.02 * 2 * M_PI * 0.05) << "the whole circle, not half of it";
    EXPECT_LT((r.path.front().position - r.path.back().position).norm(), 0.003) << "it closes";
    EXPECT_FALSE(sc.folds);
  }
}

TEST(SeamAccuracy, VGrooveMarkerFindsTheRoot) { expectPath("vgroove", "red", {10, 11}, 0.3); }

// The bundled colour sample stays valid (320x240, green marker, the thesis' green row).
TEST(SeamAccuracy, BundledSampleMatchesItsTruth) {
  const std::string dir = std::string(SEAMLINE_SOURCE_DIR) + "/data/samples/";
  const PointCloud cloud = loadCloud(dir + "usweep_d435.pcd");
  const sim::Truth truth = sim::readTruthFile(dir + "usweep_d435.truth");
  ASSERT_EQ(truth.paths.size(), 1u);
  const seam::SeamResult r = seam::extractSeam(cloud, row("green"));
  const PathScore sc = score(r.path, truth.paths[0]);
  EXPECT_LE(sc.rmse_mm, 0.3);
  EXPECT_LE(sc.start_mm, 3.0);
  EXPECT_LE(sc.end_mm, 3.0);
}

// The thesis' ordering (sort by one image coordinate) redone: it fails on a U.
TEST(SeamAccuracy, SortingByOneCoordinateFailsOnAU) {
  const sim::SimOutput s = marked("usweep", "red", 7);
  const SeamParams p = row("red");
  const seam::SmoothingSpline sp = testing::thesisSortedSpline(s.cloud, p);
  double sum2 = 0;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d x = sp.position(sp.t0 + (sp.t1 - sp.t0) * i / 99.0);
    sum2 += std::pow(distanceToPolyline(x, s.truth.paths[0]), 2);
  }
  EXPECT_GT(std::sqrt(sum2 / 100) * 1000, 3.0) << "sorting by y runs between the U's legs";
}

TEST(SeamPipeline, ArcLengthStepAndPathFileRoundTrip) {
  const sim::SimOutput s = marked("butt", "red", 4);
  SeamParams p = row("red");
  p.step = 0.005;
  const seam::SeamResult r = seam::extractSeam(s.cloud, p);
  EXPECT_NEAR(static_cast<double>(r.path.size()), 200.0 / 5 + 1, 3);
  const std::string file = ::testing::TempDir() + "/path.txt";
  seam::writePathFile(r.path, nullptr, file);
  const auto back = seam::readPathFile(file);
  ASSERT_EQ(back.size(), r.path.size());
  EXPECT_LT((back[3].position - r.path[3].position).norm(), 1e-6);
  const Eigen::Vector4d q = seam::torchQuaternion(r.path[0]);
  EXPECT_NEAR(q.norm(), 1.0, 1e-9);
}

TEST(SeamPipeline, BadInputIsAClearError) {
  const sim::SimOutput s = marked("butt", "red", 5);
  PointCloud noColour = s.cloud;
  noColour.colors.clear();
  EXPECT_THROW(seam::extractSeam(noColour, row("red")), Error);
  try {
    seam::extractSeam(s.cloud, row("green"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no point has the marker's colour"), std::string::npos) << e.what();
  }
  SeamParams inverted = row("red");
  inverted.sat = {200, 100};
  EXPECT_THROW(seam::extractSeam(s.cloud, inverted), Error);
  SeamParams outOfRange = row("red");
  outOfRange.hue = {0, 300};
  EXPECT_THROW(seam::extractSeam(s.cloud, outOfRange), Error);
  SeamParams clipped = row("red");
  clipped.clip_distance = 0.1;  // the part is 0.3 m away: everything is background
  EXPECT_THROW(seam::extractSeam(s.cloud, clipped), Error);
  SeamParams second = row("red");
  second.blob = 1;  // there is one stroke only
  try {
    seam::extractSeam(s.cloud, second);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("only 1 colour blob"), std::string::npos) << e.what();
  }
  // A handful of marked points: too few for a path.
  PointCloud few;
  for (int i = 0; i < 6; ++i) {
    few.points.emplace_back(0.001f * i, 0.f, 0.3f);
    few.colors.push_back(Rgb{220, 20, 30});
  }
  few.width = 6;
  SeamParams small = row("red");
  small.min_blob_points = 1;
  EXPECT_THROW(seam::extractSeam(few, small), Error);
}

TEST(SeamPipeline, ProgressInOrderAndACancelFromAnotherThreadStopsIt) {
  const sim::SimOutput s = marked("butt", "red", 2);
  std::vector<std::pair<double, std::string>> seen;
  Progress whole([&](double f, const std::string& stage) { seen.emplace_back(f, stage); });
  seam::extractSeam(s.cloud, row("red"), &whole);
  ASSERT_GE(seen.size(), 3u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].first, seen[i - 1].first);
  EXPECT_EQ(seen.back(), std::make_pair(1.0, std::string("done")));

  // Cancelled by another thread while the run is between its first and second report.
  std::promise<void> started, cancelled;
  std::shared_future<void> done = cancelled.get_future().share();
  std::vector<std::string> stages;
  Progress progress([&](double, const std::string& stage) {
    stages.push_back(stage);
    if (stages.size() == 1) {
      started.set_value();
      done.wait();
    }
  });
  std::thread other([&] {
    started.get_future().wait();
    progress.cancel();
    cancelled.set_value();
  });
  EXPECT_THROW(seam::extractSeam(s.cloud, row("red"), &progress), CancelledError);
  other.join();
  EXPECT_EQ(stages, std::vector<std::string>{"colour mask"});
}

}  // namespace
}  // namespace seamline
