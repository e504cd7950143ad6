// Our point-to-plane ICP against PCL's on the same surface samples (issue 25:
// the CLI's own ICP is tested against PCL's; the timings are in tests/bench).
#include <gtest/gtest.h>

#include "registration/icp.h"
#include "registration/icp_case.h"
#include "registration/pcl_icp.h"

namespace seamline {
namespace {

using testing::IcpCase;
using testing::partError;

TEST(IcpVsPcl, SameDataSameAnswerWithinAFewTenthsOfAMillimetre) {
  const IcpCase c = testing::makeIcpCase("corner", -30, 30, {1, 1, -0.5}, {0.3, -0.5, 0.8}, {0, 0, 0.03});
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
