#include <gtest/gtest.h>

#include "core/errors.h"
#include "edit/path_ops.h"

namespace seamline::edit {
namespace {

// A straight path along x, 100 mm in 10 mm samples, normal +z.
OrientedPath straight() {
  OrientedPath p;
  p.id = 3;
  for (int i = 0; i <= 10; ++i) {
    OrientedPoint q;
    q.position = {0.01 * i, 0, 0};
    q.tangent = Eigen::Vector3d::UnitX();
    q.normal = Eigen::Vector3d::UnitZ();
    p.points.push_back(q);
  }
  return p;
}

TEST(PathOps, TrimEitherEndByALength) {
  const OrientedPath p = straight();
  EXPECT_NEAR(pathLength(p.points), 0.1, 1e-15);
  const OrientedPath start = trimPath(p, PathEnd::Start, 0.025);
  EXPECT_NEAR(pathLength(start.points), 0.075, 1e-12);
  EXPECT_NEAR(start.points.front().position.x(), 0.025, 1e-15);
  EXPECT_EQ(start.points.back().position, p.points.back().position);
  const OrientedPath end = trimPath(p, PathEnd::End, 0.03);
  EXPECT_NEAR(end.points.back().position.x(), 0.07, 1e-12);
  EXPECT_EQ(end.points.front().position, p.points.front().position);
  EXPECT_EQ(end.points.back().tangent, Eigen::Vector3d::UnitX());
  // On a sample: no duplicate point.
  const OrientedPath onSample = trimPath(p, PathEnd::Start, 0.02);
  EXPECT_EQ(onSample.points.size(), 9u);
  EXPECT_THROW(trimPath(p, PathEnd::Start, 0.0995), Error);
  EXPECT_THROW(trimPath(p, PathEnd::Start, -1), Error);
}

TEST(PathOps, ReverseTwiceIsTheSamePathExactly) {
  const OrientedPath p = straight();
  const OrientedPath r = reversePath(p);
  EXPECT_EQ(r.points.front().position, p.points.back().position);
  EXPECT_EQ(r.points.front().tangent, -Eigen::Vector3d::UnitX());
  EXPECT_EQ(r.points.front().normal, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(reversePath(r) == p);
}

}  // namespace
}  // namespace seamline::edit
