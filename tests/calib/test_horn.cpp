#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "calib/calibration_file.h"
#include "calib/horn.h"
#include "core/errors.h"

namespace seamline {
namespace {

using calib::PointPair;

SimilarityTransform known(double scale = 1.0) {
  SimilarityTransform t;
  t.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  t.translation = Eigen::Vector3d(0.45, -0.62, 0.17);
  t.scale = scale;
  return t;
}

// Seven points spread through a working volume, as the paper's calibration used.
std::vector<Eigen::Vector3d> layout() {
  return {{0.1, -0.2, 0.7},  {-0.15, 0.1, 0.8},   {0.2, 0.15, 0.65}, {-0.1, -0.1, 0.9},
          {0.05, 0.2, 0.95}, {0.25, -0.05, 0.85}, {-0.2, 0.0, 0.72}};
}

std::vector<PointPair> pairsFor(const SimilarityTransform& t, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, noise);
  std::vector<PointPair> out;
  for (const auto& p : layout()) {
    PointPair pp;
    pp.sensor = p;
    pp.robot = t.apply(p) + Eigen::Vector3d(g(rng), g(rng), g(rng));
    out.push_back(pp);
  }
  return out;
}

TEST(Horn, RecoversAKnownRigidTransformExactly) {
  const SimilarityTransform t = known();
  const SimilarityTransform r = calib::solveHorn(pairsFor(t, 0, 1), false);
  EXPECT_LT((r.rotation - t.rotation).norm(), 1e-12);
  EXPECT_LT((r.translation - t.translation).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(r.scale, 1.0);
}

TEST(Horn, AgreesWithEigenUmeyamaUnderNoise) {
  for (bool withScale : {false, true}) {
    const SimilarityTransform t = known(withScale ? 1.02 : 1.0);
    const auto pairs = pairsFor(t, 0.001, 2);
    Eigen::Matrix3Xd src(3, pairs.size()), dst(3, pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      src.col(i) = pairs[i].sensor;
      dst.col(i) = pairs[i].robot;
    }
    const Eigen::Matrix4d u = Eigen::umeyama(src, dst, withScale);
    const SimilarityTransform r = calib::solveHorn(pairs, withScale);
    const Eigen::Matrix3d sR = r.scale * r.rotation;
    EXPECT_LT((sR - u.topLeftCorner<3, 3>()).norm(), 1e-9) << "scale " << withScale;
    EXPECT_LT((r.translation - u.topRightCorner<3, 1>()).norm(), 1e-9);
    // Close to the truth where it matters, inside the working volume: with noise
    // sigma per axis on n points and 6 (7 with scale) parameters the fitted map is
    // off by about sigma sqrt(3 p / n) at the points; allow twice that on average.
    EXPECT_LT(Eigen::AngleAxisd(r.rotation.transpose() * t.rotation).angle() * 180 / M_PI, 0.5);
    double mean = 0;
    for (const auto& p : layout()) mean += (r.apply(p) - t.apply(p)).norm() / layout().size();
    EXPECT_LT(mean, 2 * 0.001 * std::sqrt(3.0 * (withScale ? 7 : 6) / 7.0));
    // Horn's answer is the least-squares optimum: no worse than the true transform.
    double fitted = 0, truth = 0;
    for (const auto& p : pairs) {
      fitted += (r.apply(p.sensor) - p.robot).squaredNorm();
      truth += (t.apply(p.sensor) - p.robot).squaredNorm();
    }
    EXPECT_LE(fitted, truth + 1e-15);
  }
}

TEST(Horn, EstimatesScaleOnlyWhenAsked) {
  const SimilarityTransform t = known(0.95);
  EXPECT_NEAR(calib::solveHorn(pairsFor(t, 0, 3), true).scale, 0.95, 1e-12);
  EXPECT_DOUBLE_EQ(calib::solveHorn(pairsFor(t, 0, 3), false).scale, 1.0);
}

TEST(Horn, WeightsLetAPairBeIgnored) {
  const SimilarityTransform t = known();
  auto pairs = pairsFor(t, 0, 4);
  pairs[2].robot += Eigen::Vector3d(0.05, 0, 0);  // a bad measurement
  pairs[2].weight = 0;
  const SimilarityTransform r = calib::solveHorn(pairs, false);
  EXPECT_LT((r.translation - t.translation).norm(), 1e-9);
}

TEST(Horn, ResidualReportAsThePaperPrintedIt) {
  const SimilarityTransform t = known();
  const auto c = calib::calibrate(pairsFor(t, 0.0005, 5), calib::CalibrationOptions{});
  ASSERT_EQ(c.pairs.size(), 7u);
  double sum2 = 0;
  for (const auto& p : c.pairs) {
    EXPECT_NEAR(p.error, (p.transformed - p.robot).norm(), 1e-15);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(p.percent_error[k], std::abs((p.transformed[k] - p.robot[k]) / p.robot[k]) * 100, 1e-9);
    EXPECT_GE(p.leave_one_out_error, p.error * 0.5);
    sum2 += p.error * p.error;
  }
  EXPECT_NEAR(c.rms, std::sqrt(sum2 / 7), 1e-15);
  EXPECT_LT(c.rms, 0.001);
  for (const auto& p : c.pairs) EXPECT_FALSE(p.suspicious);
}

TEST(Horn, PercentOfTheSpanStaysSmallWhereARobotCoordinateIsNearZero) {
  // Robot points 0.6 m apart, one with y = 0.5 mm: a 0.47 mm error in y is 94 %
  // of that coordinate (the paper's figure) but 0.08 % of the span.
  std::vector<calib::PointPair> pairs;
  const Eigen::Vector3d robot[5] = {
      {0.2, 0.0005, 0.1}, {0.5, 0.3, 0.1}, {-0.1, 0.25, 0.3}, {0.3, -0.2, 0.4}, {0.1, 0.1, 0.0}};
  for (const auto& r : robot) pairs.push_back({r - Eigen::Vector3d(0.1, 0.2, -0.5), r, 1.0});
  pairs[0].robot.y() += 0.00047;
  const auto c = calib::calibrate(pairs, calib::CalibrationOptions{});
  double span = 0;
  for (const auto& a : robot)
    for (const auto& b : robot) span = std::max(span, (a - b).norm());
  EXPECT_NEAR(c.span, span, 1e-3) << "the largest distance between robot points";
  for (const auto& p : c.pairs) EXPECT_NEAR(p.percent_of_span, p.error / c.span * 100, 1e-12);
  EXPECT_GT(c.pairs[0].percent_error.y(), 20.0) << "the paper's per-axis figure, kept beside it";
  EXPECT_LT(c.pairs[0].percent_of_span, 0.1);
  const std::string table = calib::residualTable(c);
  EXPECT_NE(table.find("% of span"), std::string::npos) << table;
  EXPECT_NE(table.find("*: the robot coordinate is within 5 %"), std::string::npos) << table;
  const std::string json = calib::calibrationJson(c);
  EXPECT_NE(json.find("\"percent_of_span\""), std::string::npos);
  const auto back = calib::parseCalibrationText(calib::formatCalibrationYaml(c), "t");
  EXPECT_NEAR(back.span, c.span, 1e-9);
  EXPECT_NEAR(back.pairs[0].percent_of_span, c.pairs[0].percent_of_span, 1e-9);
}

TEST(Horn, LeaveOneOutCatchesAMismeasuredPair) {
  const SimilarityTransform t = known();
  auto pairs = pairsFor(t, 0.0003, 6);
  pairs[4].robot += Eigen::Vector3d(0, 0.012, 0);  // 12 mm off
  const auto c = calib::calibrate(pairs, calib::CalibrationOptions{});
  int flagged = 0;
  for (std::size_t i = 0; i < c.pairs.size(); ++i) flagged += c.pairs[i].suspicious;
  EXPECT_EQ(flagged, 1);
  EXPECT_TRUE(c.pairs[4].suspicious);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings.front().find("pair 5"), std::string::npos) << c.warnings.front();
}

TEST(Horn, DegenerateInputIsAClearError) {
  const SimilarityTransform t = known();
  auto two = pairsFor(t, 0, 7);
  two.resize(2);
  try {
    calib::solveHorn(two, false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 control points that are not collinear; got 2"), std::string::npos);
  }
  std::vector<PointPair> line;
  for (int i = 0; i < 5; ++i)
    line.push_back({Eigen::Vector3d(0.1 * i, 0.2 * i, 0.7), t.apply({0.1 * i, 0.2 * i, 0.7}), 1});
  EXPECT_THROW(calib::solveHorn(line, false), Error);
  std::vector<PointPair> same(4, PointPair{Eigen::Vector3d(0.1, 0.1, 0.7), Eigen::Vector3d(1, 1, 1), 1});
  EXPECT_THROW(calib::solveHorn(same, false), Error);
  auto nan = pairsFor(t, 0, 8);
  nan[1].sensor.x() = std::nan("");
  EXPECT_THROW(calib::solveHorn(nan, false), Error);
}

TEST(Horn, NearlyDegenerateLayoutsWarnWhy) {
  const SimilarityTransform t = known();
  std::vector<PointPair> almostLine;
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d p(0.1 * i, 0.0005 * (i % 2), 0.7 + 0.0003 * (i % 3));
    almostLine.push_back({p, t.apply(p), 1});
  }
  const auto c = calib::calibrate(almostLine, calib::CalibrationOptions{});
  bool collinear = false;
  for (const auto& w : c.warnings) collinear = collinear || w.find("collinear") != std::string::npos;
  EXPECT_TRUE(collinear);
  std::vector<PointPair> tiny;
  for (const auto& p : layout()) tiny.push_back({0.05 * p, t.apply(0.05 * p), 1});
  const auto d = calib::calibrate(tiny, calib::CalibrationOptions{});
  bool small = false;
  for (const auto& w : d.warnings) small = small || w.find("small volume") != std::string::npos;
  EXPECT_TRUE(small);
}

TEST(Horn, InverseMapsBack) {
  const SimilarityTransform t = known(1.1);
  const Eigen::Vector3d p(0.3, -0.2, 0.9);
  EXPECT_LT((t.inverse().apply(t.apply(p)) - p).norm(), 1e-12);
}

// A pair left out (weight 0) is listed with its residual, but the rms, the span,
// the leave-one-out flags and the warnings are about the pairs the fit uses.
TEST(Horn, APairLeftOutIsNeitherInTheRmsNorFlagged) {
  const SimilarityTransform t = known();
  auto pairs = pairsFor(t, 0.0003, 6);
  pairs[4].robot += Eigen::Vector3d(0, 0.012, 0);  // 12 mm off
  pairs[4].weight = 0;
  const auto c = calib::calibrate(pairs, calib::CalibrationOptions{});
  auto rest = pairs;
  rest.erase(rest.begin() + 4);
  const auto without = calib::calibrate(rest, calib::CalibrationOptions{});
  EXPECT_NEAR(c.rms, without.rms, 1e-12) << "the rms of the pairs used";
  EXPECT_NEAR(c.span, without.span, 1e-12);
  EXPECT_LT(c.rms, 0.001);
  ASSERT_EQ(c.pairs.size(), 7u);
  EXPECT_DOUBLE_EQ(c.pairs[4].weight, 0.0);
  EXPECT_NEAR(c.pairs[4].error, 0.012, 0.002) << "the left-out pair still shows how far off it is";
  for (const auto& p : c.pairs) EXPECT_FALSE(p.suspicious);
  for (const auto& w : c.warnings) EXPECT_EQ(w.find("pair 5"), std::string::npos) << w;
  // The weight survives the calibration file.
  const auto back = calib::parseCalibrationText(calib::formatCalibrationYaml(c), "c.yaml");
  EXPECT_DOUBLE_EQ(back.pairs[4].weight, 0.0);
  EXPECT_DOUBLE_EQ(back.pairs[3].weight, 1.0);
  EXPECT_NE(calib::residualTable(c).find("left out"), std::string::npos);
}

TEST(CalibrationFile, YamlRoundTrip) {
  const auto c = calib::calibrate(pairsFor(known(1.01), 0.0005, 9), calib::CalibrationOptions{true});
  const std::string path = ::testing::TempDir() + "/calib.yaml";
  calib::writeCalibrationFile(c, path);
  const auto r = calib::readCalibrationFile(path);
  EXPECT_LT((r.transform.rotation - c.transform.rotation).norm(), 1e-8);
  EXPECT_LT((r.transform.translation - c.transform.translation).norm(), 1e-9);
  EXPECT_NEAR(r.transform.scale, c.transform.scale, 1e-9);
  EXPECT_NEAR(r.rms, c.rms, 1e-12);
  ASSERT_EQ(r.pairs.size(), c.pairs.size());
  EXPECT_LT((r.pairs[3].transformed - c.pairs[3].transformed).norm(), 1e-9);
}

TEST(CalibrationFile, JsonHasExactlyTheDesignKeys) {
  const auto c = calib::calibrate(pairsFor(known(), 0.0005, 10), calib::CalibrationOptions{});
  const std::string j = calib::calibrationJson(c);
  for (const char* key : {"\"rotation\"", "\"translation\"", "\"scale\"", "\"quaternion\"", "\"rms\"", "\"pairs\"",
                          "\"sensor\"", "\"robot\"", "\"transformed\"", "\"error\"", "\"percent_error\"", "\"w\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_EQ(j.find("leave"), std::string::npos);
}

TEST(PairsCsv, HeaderCommentsWeightsAndErrors) {
  const auto p = calib::parsePairsCsv("# seven marks\nxs,ys,zs,xr,yr,zr\n0,0,1, 1,2,3\n0.1,0,1,1.1,2,3,0.5\n", "t");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[1].weight, 0.5);
  EXPECT_THROW(calib::parsePairsCsv("0,0,1,1,2\n", "t"), Error);
  EXPECT_THROW(calib::parsePairsCsv("0,0,1,1,2,3\n0,0,x,1,2,3\n", "t"), Error);
  EXPECT_THROW(calib::parsePairsCsv("0,0,1,1,2,nan\n", "t"), Error);
}

TEST(PairsCsv, WrittenAndReadBack) {
  std::vector<calib::PointPair> pairs(3);
  pairs[0].sensor = {0.123456789, -0.5, 1.25};
  pairs[0].robot = {1.0, 2.0, -3.000000001};
  pairs[1].sensor = {0.2, 0.1, 0.9};
  pairs[2].robot = {0.3, 0.3, 0.3};
  const std::string text = calib::formatPairsCsv(pairs);
  EXPECT_EQ(text.rfind("xs,ys,zs,xr,yr,zr\n", 0), 0u);
  EXPECT_EQ(text.find("weight"), std::string::npos);
  auto back = calib::parsePairsCsv(text, "t");
  ASSERT_EQ(back.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_LT((back[i].sensor - pairs[i].sensor).norm(), 1e-9);
    EXPECT_LT((back[i].robot - pairs[i].robot).norm(), 1e-9);
    EXPECT_EQ(back[i].weight, 1.0);
  }
  pairs[1].weight = 0.25;
  back = calib::parsePairsCsv(calib::formatPairsCsv(pairs), "t");
  EXPECT_EQ(back[1].weight, 0.25);
  EXPECT_EQ(back[0].weight, 1.0);
}

}  // namespace
}  // namespace seamline
