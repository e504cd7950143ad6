// Our point-to-plane ICP against PCL's on the same surface samples (issue 25:
// the CLI's own ICP is tested against PCL's; the timings are in tests/bench).
#include <gtest/gtest.h>

#include "core/cloud_checks.h"
#include "registration/icp.h"
#include "registration/merge_scene.h"
#include "registration/pcl_icp.h"
#include "registration/surface_samples.h"

namespace seamline {
namespace {

struct Case {
  testing::TwoSided views;
  std::vector<Eigen::Isometry3d> flange;  // view 2 misplaced
  registration::SurfaceSamples source, target;
  double voxel = 0;
  Eigen::Isometry3d belongs;  // view 2's camera where it belongs (with view 1, the reference)
};

Case misplacedCorner() {
  Case c;
  c.views = testing::twoViews("corner", -30, 30, 6);
  const auto& t = c.views;
  const Eigen::Isometry3d& W = t.robot.base_from_world;
  const Eigen::Isometry3d X = t.robot.hand_eye;
  c.flange = t.noisy_flange;
  c.flange[1] = testing::misplacement(W * Eigen::Vector3d(0, 0, 0.03), 5.0, 1.0, W.linear() * Eigen::Vector3d(0.3, -0.5, 0.8),
                                      W.linear() * Eigen::Vector3d(1, 1, -0.5)) *
                c.flange[1];
  c.voxel = std::max(0.002, 3 * measureExtent(t.clouds[0]).spacing);  // as merge chooses it
  auto samples = [&](int k) {
    const Eigen::Isometry3d pose = c.flange[k] * X;
    return registration::sampleSurface(t.clouds[k], 0, t.clouds[k].size(), pose, c.voxel, pose.translation());
  };
  c.target = samples(0);
  c.source = samples(1);
  c.belongs = (t.noisy_flange[0] * X) * (t.true_flange[0] * X).inverse() * t.true_flange[1] * X;
  return c;
}

// The largest distance between two placements of view 2's points on the part.
double partError(const Case& c, const Eigen::Isometry3d& correction) {
  const Eigen::Isometry3d placed = correction * c.flange[1] * c.views.robot.hand_eye;
  const Eigen::Vector3d part = c.views.robot.base_from_world * Eigen::Vector3d(0, 0, 0.03);
  double worst = 0;
  for (const auto& p : c.views.clouds[1].points) {
    if (!isFinite(p)) continue;
    const Eigen::Vector3d q = c.belongs * p.cast<double>();
    if ((q - part).norm() < 0.25) worst = std::max(worst, (placed * p.cast<double>() - q).norm());
  }
  return worst;
}

TEST(IcpVsPcl, SameDataSameAnswerWithinAFewTenthsOfAMillimetre) {
  const Case c = misplacedCorner();
  const registration::IcpOptions o;
  const registration::IcpResult ours = registration::alignPointToPlane(c.source, c.target, c.voxel, o);
  const Eigen::Isometry3d pcl = testing::pclPointToPlane(c.source, c.target, c.voxel, o);
  const double before = partError(c, Eigen::Isometry3d::Identity()), oursMm = partError(c, ours.correction),
               pclMm = partError(c, pcl);
  std::printf("misplaced by up to %.2f mm on the part; ours %.3f mm, PCL's %.3f mm\n", before * 1000, oursMm * 1000,
              pclMm * 1000);
  EXPECT_GT(before, 0.005);
  EXPECT_LT(oursMm, 0.0005);
  EXPECT_LT(pclMm, 0.001) << "PCL's ICP on the same samples comes back too";
  EXPECT_LE(oursMm, pclMm + 0.0002) << "ours at least as accurate as PCL's, within 0.2 mm";
}

}  // namespace
}  // namespace seamline
