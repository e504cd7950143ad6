#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <random>
#include <thread>

#include "core/errors.h"
#include "edges/edge_pipeline.h"
#include "edges/passthrough.h"
#include "edges/plane_extraction.h"
#include "edges/plane_merge.h"

namespace seamline {
namespace {

// Points on a rectangle of a plane through `origin` spanned by u, v, with normal noise.
void addPatch(PointCloud& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
              double step, double sigma, std::mt19937& rng) {
  std::normal_distribution<double> g(0, sigma);
  const Eigen::Vector3d n = u.cross(v).normalized();
  for (double a = 0; a <= u.norm(); a += step)
    for (double b = 0; b <= v.norm(); b += step)
      c.points.push_back((origin + a * u.normalized() + b * v.normalized() + g(rng) * n).cast<float>());
}

PointCloud twoPlanes(double sigma) {
  PointCloud c;
  std::mt19937 rng(3);
  addPatch(c, {0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, 0.002, sigma, rng);      // floor z = 0
  addPatch(c, {0, 0.15, 0}, {0.3, 0, 0}, {0, 0, 0.15}, 0.002, sigma, rng);  // wall y = 0.15
  c.width = static_cast<std::uint32_t>(c.size());
  c.sensor_origin = Eigen::Vector3f(0.15f, -0.5f, 0.6f);
  return c;
}

TEST(PlaneExtraction, FindsBothPlanesWithAccurateNormals) {
  const PointCloud c = twoPlanes(0.001);
  EdgeConfig cfg;
  const edges::EdgeResult r = edges::runEdgePipeline(c, cfg);
  ASSERT_EQ(r.planes.size(), 2u);
  for (const auto& p : r.planes) {
    const double toZ = std::acos(std::min(1.0, std::abs(p.model.normal.z()))) * 180 / M_PI;
    const double toY = std::acos(std::min(1.0, std::abs(p.model.normal.y()))) * 180 / M_PI;
    EXPECT_LT(std::min(toZ, toY), 0.3);
    EXPECT_GT(p.inliers.size(), 5000u);
    // Normals face the viewpoint.
    EXPECT_GT(p.model.signedDistance(c.sensor_origin.cast<double>()), 0);
  }
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_TRUE(r.lines[0].concave);
  EXPECT_NEAR(r.lines[0].angle_deg, 90, 0.5);
  EXPECT_NEAR(r.lines[0].length(), 0.3, 0.01);
}

TEST(PlaneExtraction, DeterministicForASeedAndCancellable) {
  const PointCloud c = twoPlanes(0.002);
  EdgeConfig cfg;
  const auto a = edges::runEdgePipeline(c, cfg);
  const auto b = edges::runEdgePipeline(c, cfg);
  ASSERT_EQ(a.planes.size(), b.planes.size());
  EXPECT_EQ(a.planes[0].model.normal, b.planes[0].model.normal);
  Progress progress;
  progress.cancel();
  EXPECT_THROW(edges::runEdgePipeline(c, cfg, &progress), CancelledError);
}

TEST(PlaneExtraction, ProgressIsReportedInOrder) {
  const PointCloud c = twoPlanes(0.001);
  std::vector<std::pair<double, std::string>> seen;
  Progress progress([&](double f, const std::string& stage) { seen.emplace_back(f, stage); });
  edges::runEdgePipeline(c, EdgeConfig{}, &progress);
  ASSERT_GT(seen.size(), 3u);
  for (std::size_t i = 1; i < seen.size(); ++i)
    EXPECT_GE(seen[i].first, seen[i - 1].first) << "went back at " << seen[i].second << " after " << seen[i - 1].second;
  EXPECT_EQ(seen.front().first, 0.0);
  EXPECT_EQ(seen.back(), std::make_pair(1.0, std::string("done")));
  // The stages come in the pipeline's order, each once as a run.
  const std::vector<std::string> order{"pass-through", "voxel grid", "planes",  "merge",
                                       "inliers",      "lines",      "corners", "done"};
  std::size_t at = 0;
  for (const auto& [f, stage] : seen) {
    const auto it = std::find(order.begin(), order.end(), stage);
    ASSERT_NE(it, order.end()) << "unknown stage " << stage;
    const auto k = static_cast<std::size_t>(it - order.begin());
    EXPECT_GE(k, at) << stage << " after " << order[at];
    at = std::max(at, k);
  }
  EXPECT_EQ(at, order.size() - 1);
}

TEST(PlaneExtraction, CancelFromAnotherThreadStopsARunningPipeline) {
  const PointCloud c = twoPlanes(0.001);
  std::promise<void> started, cancelled;
  std::shared_future<void> cancelledFuture = cancelled.get_future().share();
  std::vector<std::string> stages;
  Progress* shared = nullptr;
  Progress progress([&](double, const std::string& stage) {
    stages.push_back(stage);
    if (stage == "planes" && stages.size() >= 3 && std::count(stages.begin(), stages.end(), "planes") == 1) {
      started.set_value();
      cancelledFuture.wait();  // the other thread has cancelled: the next check must stop the run
    }
  });
  shared = &progress;
  std::thread canceller([&] {
    started.get_future().wait();
    shared->cancel();
    cancelled.set_value();
  });
  EXPECT_THROW(edges::runEdgePipeline(c, EdgeConfig{}, &progress), CancelledError);
  canceller.join();
  EXPECT_TRUE(progress.isCancelled());
  EXPECT_EQ(std::count(stages.begin(), stages.end(), "done"), 0) << "the run went on to the end";
  EXPECT_EQ(std::count(stages.begin(), stages.end(), "lines"), 0) << "the run went on past the planes";
}

TEST(PlaneMerge, NoiseSlicesOfOneSurfaceBecomeOnePlane) {
  // Noise three times the threshold slices a surface; the merge must join the slices.
  PointCloud c;
  std::mt19937 rng(4);
  addPatch(c, {0, 0, 0}, {0.4, 0, 0}, {0, 0.4, 0}, 0.002, 0.006, rng);
  c.width = static_cast<std::uint32_t>(c.size());
  c.sensor_origin = Eigen::Vector3f(0.2f, 0.2f, 1.0f);
  EdgeConfig cfg;
  cfg.planes.distance_threshold = 0.004;
  cfg.planes.voxel_size = 0.003;
  cfg.merge.enabled = false;
  const auto sliced = edges::runEdgePipeline(c, cfg);
  cfg.merge.enabled = true;
  cfg.merge.max_distance = 0.015;
  const auto merged = edges::runEdgePipeline(c, cfg);
  EXPECT_GT(sliced.raw_planes.size(), 1u) << "the test needs a sliced surface";
  EXPECT_EQ(merged.planes.size(), 1u);
  EXPECT_LT(std::acos(std::min(1.0, std::abs(merged.planes[0].model.normal.z()))) * 180 / M_PI, 0.5);
}

TEST(PlaneMerge, TheTwoFacesOfAPlateStaySeparate) {
  // A 10 mm plate lying on a bigger plane: parallel, closer than merge.max_distance,
  // but a different surface (their footprints do not overlap).
  PointCloud c;
  std::mt19937 rng(5);
  for (int side = 0; side < 4; ++side) {
    // The table around the plate (a frame of four strips).
    const double x0[4] = {0, 0, 0, 0.3}, y0[4] = {0, 0.3, 0.1, 0.1};
    const double dx[4] = {0.4, 0.4, 0.1, 0.1}, dy[4] = {0.1, 0.1, 0.2, 0.2};
    addPatch(c, {x0[side], y0[side], 0}, {dx[side], 0, 0}, {0, dy[side], 0}, 0.002, 0.001, rng);
  }
  addPatch(c, {0.1, 0.1, 0.010}, {0.2, 0, 0}, {0, 0.2, 0}, 0.002, 0.001, rng);
  c.width = static_cast<std::uint32_t>(c.size());
  c.sensor_origin = Eigen::Vector3f(0.2f, 0.2f, 1.0f);
  const auto r = edges::runEdgePipeline(c, EdgeConfig{});
  ASSERT_EQ(r.planes.size(), 2u);
  EXPECT_NEAR(std::abs(r.planes[0].model.d - r.planes[1].model.d), 0.010, 0.0015);
}

TEST(PassThrough, LimitsAndErrors) {
  PointCloud c = twoPlanes(0.0);
  PassThroughParams p;
  p.z = Range{0.05, 1.0};
  const auto kept = edges::passThrough(c, p, Eigen::Vector3d::Zero());
  for (auto i : kept) EXPECT_GE(c.points[i].z(), 0.05f);
  p.z = Range{5, 6};
  EXPECT_THROW(edges::passThrough(c, p, Eigen::Vector3d::Zero()), Error);
  PointCloud nan;
  nan.points.assign(100, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  try {
    edges::passThrough(nan, PassThroughParams{}, Eigen::Vector3d::Zero());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no valid points"), std::string::npos);
  }
}

TEST(EdgePipeline, TooFewPointsForAPlaneIsAClearError) {
  PointCloud c;
  for (int i = 0; i < 20; ++i) c.points.emplace_back(0.01f * i, 0.f, 1.f);
  c.width = 20;
  EXPECT_THROW(edges::runEdgePipeline(c, EdgeConfig{}), Error);
}

TEST(EdgePipeline, RerunFromLinesKeepsPlanes) {
  const PointCloud c = twoPlanes(0.001);
  EdgeConfig cfg;
  auto r = edges::runEdgePipeline(c, cfg);
  const auto normal = r.planes[0].model.normal;
  cfg.lines.min_length = 0.5;  // longer than the seam: no line left
  edges::rerunEdgePipeline(c, cfg, edges::EdgeStage::Lines, r);
  EXPECT_EQ(r.planes[0].model.normal, normal);
  EXPECT_TRUE(r.lines.empty());
}

}  // namespace
}  // namespace seamline
