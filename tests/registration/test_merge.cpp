// One part scanned from several robot poses (issue 25): two captures of the T
// joint from its two sides, merged in the robot base by the flange poses and the
// hand-eye transform; both fillets found; a misplaced view brought back by ICP.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "edges/edge_pipeline.h"
#include "registration/merge_scene.h"
#include "registration/merge_views.h"

namespace seamline {
namespace {

using testing::TwoSided;

struct FilletError {
  bool found = false;
  double deg = 0, mm = 0;
};

// The detected concave line nearest each true fillet (the scene's, in the base).
std::vector<FilletError> filletErrors(const TwoSided& t, const edges::EdgeResult& r) {
  std::vector<FilletError> out;
  for (const auto& e : t.scene.edges) {
    if (!e.seam) continue;
    const Eigen::Vector3d a = t.robot.base_from_world * e.p0, b = t.robot.base_from_world * e.p1;
    const Eigen::Vector3d d = (b - a).normalized(), mid = 0.5 * (a + b);
    FilletError best;
    for (const auto& l : r.lines) {
      if (!l.concave) continue;
      const Eigen::Vector3d dl = (l.p1 - l.p0).normalized();
      const double deg = std::acos(std::min(1.0, std::abs(d.dot(dl)))) * 180 / M_PI;
      const Eigen::Vector3d q = mid - l.p0;
      const double mm = (q - q.dot(dl) * dl).norm() * 1000;
      if (deg < 5 && mm < 10 && (!best.found || mm < best.mm)) best = {true, deg, mm};
    }
    out.push_back(best);
  }
  return out;
}

void expectBothFillets(const TwoSided& t, const PointCloud& merged, double mm, double deg) {
  const edges::EdgeResult r = edges::runEdgePipeline(merged, EdgeConfig{});
  const auto errors = filletErrors(t, r);
  ASSERT_EQ(errors.size(), 2u);
  for (std::size_t k = 0; k < errors.size(); ++k) {
    ASSERT_TRUE(errors[k].found) << "fillet " << k << " not found";
    EXPECT_LT(errors[k].mm, mm) << "fillet " << k;
    EXPECT_LT(errors[k].deg, deg) << "fillet " << k;
    std::printf("fillet %zu: %.3f mm, %.3f deg\n", k, errors[k].mm, errors[k].deg);
  }
}

// The largest distance of a capture's points near the part (within 0.25 m of
// `centre`, base frame) between two placements, and the rms over all its points.
std::pair<double, double> placementError(const PointCloud& cloud, const Eigen::Isometry3d& a,
                                         const Eigen::Isometry3d& b, const Eigen::Vector3d& centre) {
  double worst = 0, sum = 0;
  std::size_t n = 0;
  for (const auto& p : cloud.points) {
    if (!isFinite(p)) continue;
    const Eigen::Vector3d q = b * p.cast<double>();
    const double d = (a * p.cast<double>() - q).norm();
    if ((q - centre).norm() < 0.25) worst = std::max(worst, d);
    sum += d * d;
    ++n;
  }
  return {worst, std::sqrt(sum / double(n))};
}

TEST(Merge, TwoSidesOfATJointWithNoisyFlangePosesGiveBothFillets) {
  const TwoSided t = testing::twoSidedTJoint(3);
  const registration::MergeResult m = registration::mergeViews(t.clouds, t.noisy_flange, t.robot.hand_eye, {});
  expectBothFillets(t, m.cloud, 1.0, 1.0);
  ASSERT_EQ(m.cloud.views.size(), 2u);
  EXPECT_EQ(m.cloud.views[1].begin, m.views[0].points);
  // Each view's sensor: the camera's position in the base.
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d truth = (t.true_flange[k] * t.robot.hand_eye).translation();
    EXPECT_LT((m.cloud.views[k].origin.cast<double>() - truth).norm(), 0.001);
  }
}

struct Refined {
  registration::MergeResult merge;
  std::pair<double, double> before, after;  // view 2's placement error: largest, rms (m)
};

// View 2's flange pose misplaced by `mm` along `direction` and `deg` about
// `axis` through `pivot` (world frame), then merged with --refine.
Refined refineMisplaced(const TwoSided& t, double mm, const Eigen::Vector3d& direction, double deg,
                        const Eigen::Vector3d& axis, const Eigen::Vector3d& pivot = {0, 0, 0.03}) {
  const Eigen::Isometry3d& W = t.robot.base_from_world;
  std::vector<Eigen::Isometry3d> flange = t.noisy_flange;
  flange[1] = testing::misplacement(W * pivot, mm, deg, W.linear() * axis, W.linear() * direction) * flange[1];
  const Eigen::Isometry3d X = t.robot.hand_eye;
  registration::MergeOptions o;
  o.refine = true;
  Refined r{registration::mergeViews(t.clouds, flange, X, o), {}, {}};
  // Where view 2 belongs: with view 1, the reference, as its flange pose put it.
  const Eigen::Isometry3d view1Error = (t.noisy_flange[0] * X) * (t.true_flange[0] * X).inverse();
  const Eigen::Isometry3d belongs = view1Error * t.true_flange[1] * X;
  const Eigen::Vector3d part = W * Eigen::Vector3d(0, 0, 0.03);
  r.before = placementError(t.clouds[1], flange[1] * X, belongs, part);
  r.after = placementError(t.clouds[1], r.merge.views[1].sensor_pose, belongs, part);
  std::printf(
      "view 2 misplaced by up to %.2f mm on the part (rms %.2f); after ICP up to %.3f mm (rms %.3f); correction %.2f "
      "mm "
      "%.3f deg; overlap rms %.3f -> %.3f mm over %zu samples; %d directions fixed\n",
      r.before.first * 1000, r.before.second * 1000, r.after.first * 1000, r.after.second * 1000,
      r.merge.views[1].correction_translation * 1000, r.merge.views[1].correction_rotation_deg,
      r.merge.overlap_rms_before * 1000, r.merge.overlap_rms_after * 1000, r.merge.views[1].overlap,
      r.merge.views[1].constrained);
  return r;
}

// The inside corner's floor and two walls, seen by both views, fix all six
// directions: a view misplaced by 5 mm and 1 deg comes back within 0.5 mm.
TEST(Merge, RefineBringsAViewOfTheInsideCornerMisplacedByFiveMillimetresAndADegreeBack) {
  const TwoSided t = testing::twoViews("corner", -30, 30, 6);
  const Refined r = refineMisplaced(t, 5.0, {1, 1, -0.5}, 1.0, {0.3, -0.5, 0.8});
  EXPECT_GT(r.before.second, 0.005);
  EXPECT_LT(r.after.first, 0.0005) << "every point of the part within half a millimetre of where it belongs";
  EXPECT_EQ(r.merge.views[1].constrained, 6);
  EXPECT_TRUE(r.merge.warnings.empty());
  EXPECT_LT(r.merge.overlap_rms_after, r.merge.overlap_rms_before);
}

// The T joint seen from both sides of its web shares the table, the plate's and
// the web's tops and thin ends (too thin for Kinect noise to give them a
// normal): they fix the height above the table and the tilt, not the place
// along it. A view 5 mm too high and tilted by 1 deg (about a line on the table:
// a tilt about a higher line also shifts it along the table, by the height
// times the angle) comes back within 0.5 mm and both fillets are found.
TEST(Merge, RefineOnTheTwoSidedTJointCorrectsWhatItsOverlapFixes) {
  const TwoSided t = testing::twoSidedTJoint(4);
  const Refined r = refineMisplaced(t, 5.0, {0, 0, 1}, 1.0, {1, 1, 0}, {0, 0, 0});
  EXPECT_GT(r.before.second, 0.005);
  EXPECT_LT(r.after.first, 0.0005);
  EXPECT_EQ(r.merge.views[1].constrained, 3);
  expectBothFillets(t, r.merge.cloud, 1.0, 1.0);
}

// No shared surface faces across the web: a view shifted that way is not moved
// (it would only slide on the planes) and the report says so.
TEST(Merge, RefineLeavesAlonePlacesItsOverlapDoesNotFix) {
  const TwoSided t = testing::twoSidedTJoint(4);
  const Refined r = refineMisplaced(t, 5.0, {0, 1, 0}, 0.0, {0, 0, 1});
  EXPECT_NEAR(r.after.first, r.before.first, 0.0005) << "neither better nor worse than the flange pose";
  ASSERT_EQ(r.merge.warnings.size(), 1u);
  EXPECT_NE(r.merge.warnings[0].find("fixes only 3 of 6 directions: it was not moved along"), std::string::npos)
      << r.merge.warnings[0];
}

TEST(Merge, OneCaptureIsMappedIntoTheBase) {
  const TwoSided t = testing::twoSidedTJoint(5);
  const registration::MergeResult m = registration::mergeViews({t.clouds[0]}, {t.true_flange[0]}, t.robot.hand_eye, {});
  EXPECT_TRUE(m.cloud.views.empty()) << "one sensor: its position is the sensor origin";
  EXPECT_LT((m.cloud.sensor_origin.cast<double>() - (t.true_flange[0] * t.robot.hand_eye).translation()).norm(), 1e-5);
  EXPECT_EQ(m.cloud.size(), m.views[0].points);
}

TEST(Merge, BadInputsAreErrors) {
  const TwoSided t = testing::twoSidedTJoint(5);
  EXPECT_THROW(registration::mergeViews(t.clouds, {t.noisy_flange[0]}, t.robot.hand_eye, {}), Error);
  PointCloud twoViews = t.clouds[0];
  twoViews.views = {{0, {0, 0, 0}}, {100, {1, 0, 0}}};
  EXPECT_THROW(registration::mergeViews({twoViews, t.clouds[1]}, t.noisy_flange, t.robot.hand_eye, {}), Error);
  PointCloud empty;
  empty.points.assign(10, Eigen::Vector3f::Constant(NAN));
  EXPECT_THROW(registration::mergeViews({empty, t.clouds[1]}, t.noisy_flange, t.robot.hand_eye, {}), Error);
}

}  // namespace
}  // namespace seamline
