#include <gtest/gtest.h>

#include "edit/feature_snap.h"
#include "edit/line_ops.h"

namespace seamline::edit {
namespace {

TEST(FeatureSnap, NearestCornerOrLineEndWithinReach) {
  LineSet set;
  addLine(set, {0, 0, 1}, {0.2, 0, 1}).apply(set);
  const std::vector<Eigen::Vector3d> corners = {{0.2, 0, 1}, {0.5, 0.5, 1}};
  const auto targets = snapTargets(corners, set);
  ASSERT_EQ(targets.size(), 4u);
  // A corner and a line end in the same place: the corner.
  auto t = nearestTarget({0.201, 0.002, 1}, targets, 0.015);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->what, "corner 0");
  t = nearestTarget({0.004, 0.003, 1.001}, targets, 0.015);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->point, Eigen::Vector3d(0, 0, 1));
  EXPECT_NE(t->what.find("start"), std::string::npos);
  // Beyond reach: nothing.
  EXPECT_FALSE(nearestTarget({0.1, 0.1, 1}, targets, 0.015));
  EXPECT_FALSE(nearestTarget({0, 0, 1}, {}, 0.015));
}

}  // namespace
}  // namespace seamline::edit
