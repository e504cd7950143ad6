// Free-space sides without a viewpoint, and several clouds with one viewpoint
// each (issue 11 item 2, issue 13 item 7): concave/convex against the truth.
#include <gtest/gtest.h>

#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "edges/edge_pipeline.h"
#include "sim/simulator.h"
#include "support/seam_match.h"

namespace seamline {
namespace {

// The cloud and its truth moved into the scene's world frame (z up, the table
// at z = 0), as a robot-mounted scanner writes them; the sensor origin is set to
// `origin` (the camera's eye, or the origin as such files carry).
struct WorldScan {
  PointCloud cloud;
  sim::Truth truth;
  Eigen::Vector3d eye;
};

WorldScan toWorld(const sim::SimOutput& s, bool keepEye) {
  WorldScan w;
  const Eigen::Matrix3d R = s.camera.world_from_camera;
  auto map = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(s.camera.eye + R * p); };
  w.cloud = s.cloud;
  for (auto& p : w.cloud.points)
    if (isFinite(p)) p = map(p.cast<double>()).cast<float>();
  w.eye = s.camera.eye;
  w.cloud.sensor_origin = keepEye ? Eigen::Vector3f(s.camera.eye.cast<float>()) : Eigen::Vector3f::Zero();
  w.truth = s.truth;
  for (auto& e : w.truth.edges) {
    e.p0 = map(e.p0);
    e.p1 = map(e.p1);
    e.full_p0 = map(e.full_p0);
    e.full_p1 = map(e.full_p1);
  }
  return w;
}

sim::SimOutput tjoint(double azimuth, std::uint64_t seed) {
  SimParams sp;
  sp.azimuth_deg = azimuth;
  sp.seed = seed;
  return sim::simulate("tjoint", sp);
}

void expectSeamsConcave(const sim::Truth& truth, const edges::EdgeResult& r) {
  const testing::SceneScore score = testing::scoreEdges(truth, r.lines);
  SCOPED_TRACE(score.describe());
  ASSERT_FALSE(score.seams.empty());
  for (const auto& m : score.seams) {
    ASSERT_TRUE(m.found);
    EXPECT_TRUE(r.lines[m.line].concave) << "seam line " << m.line << " is labelled convex";
    EXPECT_LT(m.position_mm, 1.0);
  }
  // The contact edges of the base plate on the table are concave too; the web's
  // top edges are convex: no more concave lines than true concave edges seen.
  EXPECT_LE(score.extra_concave, 2);
}

TEST(WorldFrame, OriginInsideTheCloudMeansSidesFromTheData) {
  const WorldScan w = toWorld(tjoint(20, 5), /*keepEye=*/false);
  const edges::EdgeResult r = edges::runEdgePipeline(w.cloud, EdgeConfig{});
  EXPECT_TRUE(r.sides_from_data);
  expectSeamsConcave(w.truth, r);
  // Every plane faces where the camera was (the truth of the free side).
  for (const auto& p : r.planes) {
    EXPECT_TRUE(p.oriented_by_viewpoint) << "plane " << p.id << " kept a guess";
    EXPECT_GT(p.model.signedDistance(w.eye), 0) << "plane " << p.id << " faces away from the sensor";
  }
}

TEST(WorldFrame, NoPositionGivenMeansSidesFromTheData) {
  const WorldScan w = toWorld(tjoint(-10, 6), /*keepEye=*/true);
  EdgeConfig c;
  c.viewpoint.from_file = false;  // and position [0, 0, 0]: unknown
  const edges::EdgeResult r = edges::runEdgePipeline(w.cloud, c);
  EXPECT_TRUE(r.sides_from_data);
  for (const auto& p : r.planes) EXPECT_GT(p.model.signedDistance(w.eye), 0) << "plane " << p.id;
  // With the position given, it is used.
  c.viewpoint.position = w.eye;
  const edges::EdgeResult g = edges::runEdgePipeline(w.cloud, c);
  EXPECT_FALSE(g.sides_from_data);
  expectSeamsConcave(w.truth, g);
}

TEST(WorldFrame, CameraFrameCloudsKeepTheirViewpoint) {
  const sim::SimOutput s = tjoint(0, 7);
  const edges::EdgeResult r = edges::runEdgePipeline(s.cloud, EdgeConfig{});
  EXPECT_FALSE(r.sides_from_data);
  expectSeamsConcave(s.truth, r);
}

TEST(SeveralClouds, EachPointIsJudgedFromItsOwnSensor) {
  // Two registered views from opposite sides of the web: each sees one fillet.
  const WorldScan a = toWorld(tjoint(-60, 8), true);
  const WorldScan b = toWorld(tjoint(120, 9), true);
  std::vector<PointCloud> clouds{a.cloud, b.cloud};
  EXPECT_TRUE(overlapWarnings(clouds, {"a.pcd", "b.pcd"}).empty()) << "registered views overlap (the base plate)";
  const PointCloud joined = concatenateClouds(clouds);
  ASSERT_EQ(joined.views.size(), 2u);
  EXPECT_EQ(joined.views[1].begin, a.cloud.size());
  const edges::EdgeResult r = edges::runEdgePipeline(joined, EdgeConfig{});
  EXPECT_FALSE(r.sides_from_data);
  // Every plane faces the sensor that saw most of it: none faces away from both.
  for (const auto& p : r.planes)
    EXPECT_TRUE(p.model.signedDistance(a.eye) > 0 || p.model.signedDistance(b.eye) > 0) << "plane " << p.id;
  // Both fillets are found and concave: with the first cloud's viewpoint only,
  // the far face of the web would face the wrong way.
  sim::Truth both = a.truth;
  for (auto& e : both.edges) e.visible_fraction = 1.0;
  const testing::SceneScore score = testing::scoreEdges(both, r.lines);
  SCOPED_TRACE(score.describe());
  int fillets = 0;
  for (const auto& m : score.seams) {
    EXPECT_LT(m.position_mm, 1.0);
    fillets += m.found && m.position_mm < 2 && r.lines[m.line].concave;
  }
  EXPECT_EQ(fillets, 2);

  // The old behaviour for comparison: one viewpoint for all points. The far
  // face of the web then faces the first sensor too, the two faces look like
  // slices of one surface and are merged: one fillet is lost.
  PointCloud one = joined;
  one.views.clear();
  const edges::EdgeResult single = edges::runEdgePipeline(one, EdgeConfig{});
  const testing::SceneScore old = testing::scoreEdges(both, single.lines);
  int oldFillets = 0;
  for (const auto& m : old.seams) oldFillets += m.found && m.position_mm < 2 && single.lines[m.line].concave;
  EXPECT_LT(oldFillets, 2) << "the test shows nothing: one viewpoint finds both fillets too";
}

TEST(SeveralClouds, UnregisteredCloudsAreReported) {
  SimParams sp;
  sp.table = false;  // the parts alone: a table fills both frames and would overlap anyway
  sp.seed = 10;
  const sim::SimOutput a = sim::simulate("tjoint", sp);
  sp.azimuth_deg = 40;
  sp.seed = 11;
  PointCloud b = sim::simulate("tjoint", sp).cloud;
  for (auto& p : b.points) p += Eigen::Vector3f(0.8f, 0.0f, 0.0f);  // not registered: another frame
  const auto warnings = overlapWarnings({a.cloud, b}, {"left.pcd", "right.pcd"});
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("left.pcd"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("registered"), std::string::npos) << warnings[0];
  EXPECT_TRUE(overlapWarnings({a.cloud}, {"one.pcd"}).empty());
}

}  // namespace
}  // namespace seamline
