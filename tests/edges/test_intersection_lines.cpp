#include <gtest/gtest.h>

#include "edges/corners.h"
#include "edges/intersection_lines.h"

namespace seamline {
namespace {

TEST(IntersectionLines, LineOfTwoPlanesLiesOnBoth) {
  edges::PlaneModel a, b;
  a.normal = Eigen::Vector3d(0, 0, 1);
  a.d = -0.2;  // z = 0.2
  b.normal = Eigen::Vector3d(1, 1, 0).normalized();
  b.d = -0.5 * b.normal.dot(Eigen::Vector3d(1, 0, 0));
  edges::Line3 l;
  ASSERT_TRUE(edges::intersectPlanes(a, b, l));
  for (double t : {-1.0, 0.0, 2.0}) {
    const Eigen::Vector3d q = l.point + t * l.dir;
    EXPECT_NEAR(a.signedDistance(q), 0, 1e-12);
    EXPECT_NEAR(b.signedDistance(q), 0, 1e-12);
  }
  EXPECT_FALSE(edges::intersectPlanes(a, a, l));
}

TEST(IntersectionLines, RunsSplitAtGapsAndOverlap) {
  const auto runs = edges::runsOf({0.0, 0.01, 0.02, 0.1, 0.11, 0.3}, 0.03);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_DOUBLE_EQ(runs[0].t1, 0.02);
  const auto o = edges::overlapRuns({{0.0, 0.2, 5}}, {{0.05, 0.5, 5}, {0.6, 0.7, 5}}, 0.02);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_DOUBLE_EQ(o[0].t0, 0.05);
  EXPECT_DOUBLE_EQ(o[0].t1, 0.2);
}

TEST(IntersectionLines, DenseRunsIgnoreSparseStragglers) {
  std::vector<double> t;
  for (int i = 0; i <= 1000; ++i) t.push_back(i * 0.0002);  // dense 0..0.2
  t.push_back(0.205);                                       // two flying pixels beyond the end
  t.push_back(0.209);
  const auto runs = edges::denseRunsOf(t, 0.015, 0.002);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_NEAR(runs[0].t1, 0.2, 0.0021);
  EXPECT_NEAR(runs[0].t0, 0.0, 0.0021);
  EXPECT_LT(runs[0].t1, 0.2001) << "the stragglers must not extend the run";
}

TEST(IntersectionLines, KfRuleReadAsCloseEnoughToTouch) {
  edges::Plane a, b;
  a.min = {0, 0, 0};
  a.max = {0.3, 0.3, 0};
  a.centroid = {0.15, 0.15, 0};
  b.min = {0, 0.3, 0};
  b.max = {0.3, 0.3, 0.2};
  b.centroid = {0.15, 0.3, 0.1};
  EXPECT_TRUE(edges::kfAdjacent(a, b, 0.6));
  b.min.y() = b.max.y() = 1.0;
  b.centroid.y() = 1.0;
  EXPECT_FALSE(edges::kfAdjacent(a, b, 0.6));
}

TEST(IntersectionLines, DuplicatesKeepTheBestSupported) {
  edges::EdgeLine a, b, c;
  a.p0 = {0, 0, 0};
  a.p1 = {0.3, 0, 0};
  a.support = 50;
  b.p0 = {0.02, 0.004, 0};
  b.p1 = {0.25, 0.004, 0.001};
  b.support = 10;
  c.p0 = {0, 0.1, 0};
  c.p1 = {0.3, 0.1, 0};
  c.support = 5;
  const auto kept = edges::suppressDuplicateLines({b, a, c}, LineParams{});
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].support, 50);
  EXPECT_EQ(kept[1].support, 5);
}

TEST(Corners, ThreePlanesMeetAtOnePoint) {
  std::vector<edges::Plane> planes(3);
  planes[0].model.normal = {0, 0, 1};
  planes[0].model.d = 0;
  planes[1].model.normal = {0, 1, 0};
  planes[1].model.d = -0.1;
  planes[2].model.normal = {1, 0, 0};
  planes[2].model.d = 0.2;
  for (int i = 0; i < 3; ++i) planes[i].id = i;
  auto line = [](int i, int j, Eigen::Vector3d p0, Eigen::Vector3d p1) {
    edges::EdgeLine l;
    l.planes = {i, j};
    l.p0 = p0;
    l.p1 = p1;
    return l;
  };
  const std::vector<edges::EdgeLine> lines{line(0, 1, {-0.19, 0.1, 0}, {0.1, 0.1, 0}),
                                           line(0, 2, {-0.2, 0.09, 0}, {-0.2, -0.2, 0}),
                                           line(1, 2, {-0.2, 0.1, 0.01}, {-0.2, 0.1, 0.2})};
  const auto corners = edges::findCorners(planes, lines, CornerParams{});
  ASSERT_EQ(corners.size(), 1u);
  EXPECT_TRUE(corners[0].point.isApprox(Eigen::Vector3d(-0.2, 0.1, 0), 1e-9));
}

}  // namespace
}  // namespace seamline
