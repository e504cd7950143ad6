// Torch clearance (issue 24, item 7): the distance to the torch's solid, the
// k-d tree search against brute force, and the scene of the issue: a T joint
// with a wall 30 mm beside its fillet, where the bisector torch hits the wall;
// the check flags it and the suggested angles clear it.
#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"
#include "poses/torch_clearance.h"
#include "poses/torch_poses.h"
#include "sim/multi_view.h"

namespace {

using namespace seamline;
using V = Eigen::Vector3d;

// Tool z points into the joint: a torch whose z is -world z stands above its
// tool centre point.
poses::Pose downward(const V& tcp) {
  poses::Pose p;
  p.position = tcp;
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, V::UnitX()));  // tool z = -world z
  return p;
}

TEST(TorchClearance, DistanceToTheNozzleAndTheCone) {
  TorchParams t;  // tip 15 mm, nozzle r 9 mm over 40 mm, cone to r 20 mm over 120 mm
  const poses::Pose p = downward(V::Zero());
  EXPECT_NEAR(poses::torchDistance(t, p, V(0, 0, 0.005)), 0.010, 1e-12);      // below the nozzle's front
  EXPECT_EQ(poses::torchDistance(t, p, V(0.005, 0, 0.030)), 0.0);             // inside the nozzle
  EXPECT_NEAR(poses::torchDistance(t, p, V(0.019, 0, 0.030)), 0.010, 1e-12);  // beside it
  // Beside the cone halfway up: its radius there is 14.5 mm, the side leans by atan(11/120).
  const double lean = std::atan2(0.011, 0.120);
  EXPECT_NEAR(poses::torchDistance(t, p, V(0.0245, 0, 0.115)), 0.010 * std::cos(lean), 1e-9);
  EXPECT_NEAR(poses::torchDistance(t, p, V(0, 0, 0.185)), 0.010, 1e-12);  // above the body's end
}

TEST(TorchClearance, TheTreeSearchEqualsBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.15f, 0.15f);
  PointCloud cloud;
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 20000; ++i) points.emplace_back(u(rng), u(rng), u(rng) + 0.15f);
  // Each point three times: its voxel's centroid is the point (two of them in
  // one 0.1 mm voxel of the 27 litres: about 1 in 140 draws; the size shows it).
  for (const auto& q : points) cloud.points.insert(cloud.points.end(), 3, q);
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
  const poses::ClearanceCloud index(cloud, 0.0001);
  EXPECT_EQ(index.size(), points.size());
  TorchParams t;
  const double reach = 0.02;
  for (int k = 0; k < 20; ++k) {
    poses::Pose p;
    p.position = V(u(rng), u(rng), u(rng));
    p.orientation = Eigen::Quaterniond::UnitRandom();
    double brute = poses::SeamClearance::kFar;
    for (const auto& q : points) {
      if ((q.cast<double>() - p.position).norm() < t.seam_radius) continue;
      const double d = poses::torchDistance(t, p, q.cast<double>());
      if (d <= reach) brute = std::min(brute, d);
    }
    const double found = index.clearance(t, p, reach);
    if (std::isinf(brute))
      EXPECT_TRUE(std::isinf(found)) << "pose " << k;
    else
      EXPECT_NEAR(found, brute, 1e-6) << "pose " << k;  // the centroid in float
  }
}

// The +y fillet of the web, in the world frame: base plate (normal +z) and the
// web's +y face (normal +y).
LinesFile webFillet() {
  LineRecord l;
  l.p0 = V(-0.12, 0.005, 0.010);
  l.p1 = V(0.12, 0.005, 0.010);
  l.has_extra = true;
  l.id = 1;
  l.normal0 = V(0, 0, 1);
  l.normal1 = V(0, 1, 0);
  l.concave = true;
  LinesFile f;
  f.lines.push_back(l);
  return f;
}

// The scene's clouds (a Kinect at 0.75 m, from `views` poses half a turn
// apart) in the world frame (the fillet's frame above); the wall of
// tjointwall `wall_height` high.
PointCloud worldCloud(const std::string& scene, double wall_height = SimParams{}.wall_height, int views = 1) {
  SimParams sp;
  sp.wall_height = wall_height;
  sp.views = views;
  sp.view_step_deg = 180;
  PointCloud world;
  for (const PointCloud& c : sim::simulateViews(scene, sp).clouds)
    for (const auto& q : c.points)
      if (q.allFinite()) world.points.push_back(q);
  world.width = static_cast<std::uint32_t>(world.points.size());
  world.height = 1;
  return world;
}

std::vector<poses::Pose> filletPoses(double work, double travel) {
  poses::PoseOptions o;
  o.work_angle_deg = work;
  o.travel_angle_deg = travel;
  return poses::posesForLines(webFillet(), o).seams.at(0).poses;
}

// The default torch (an 18 mm nozzle 15 mm from the tool centre point) at the
// web's +y fillet, an 18 mm wall 30 mm beside the web: on the bisector the
// nozzle runs into the wall; a steeper torch (toward the web) clears both.
TEST(TorchClearance, AWallBesideTheSeamIsFlaggedAndTheSuggestionClearsIt) {
  TorchParams t;
  const double voxel = poses::ClearanceCloud::voxelFor(t.clearance);
  const poses::ClearanceCloud wall(worldCloud("tjointwall"), voxel);
  const std::vector<poses::Pose> bisector = filletPoses(0, 0);
  const poses::SeamClearance c = poses::checkClearance(wall, t, bisector, 0, 0, filletPoses);
  std::printf(
      "bisector: nearest %.1f mm, %zu of %zu poses flagged; suggested: work %.1f, travel %.1f deg, nearest %.1f mm\n",
      c.nearest * 1e3, c.flagged.size(), bisector.size(), c.work_angle_deg, c.travel_angle_deg,
      c.suggested_nearest * 1e3);
  EXPECT_GE(c.flagged.size(), 20u);  // of 25 weld poses (the wall runs along the whole seam)
  EXPECT_LT(c.nearest, 0.001);       // the nozzle is at the wall
  ASSERT_TRUE(c.suggested);
  EXPECT_LT(c.work_angle_deg, 0);  // toward the web
  EXPECT_GE(c.suggested_nearest, t.clearance);
  EXPECT_TRUE(t.work_limits.contains(c.work_angle_deg));
  EXPECT_TRUE(t.travel_limits.contains(c.travel_angle_deg));
  // Checked again at the suggested angles: nothing flagged, nothing suggested.
  const poses::SeamClearance again = poses::checkClearance(wall, t, filletPoses(c.work_angle_deg, c.travel_angle_deg),
                                                           c.work_angle_deg, c.travel_angle_deg, filletPoses);
  EXPECT_TRUE(again.flagged.empty()) << again.nearest;
  EXPECT_FALSE(again.suggested);
  // Without the wall the bisector is clear.
  const poses::ClearanceCloud open(worldCloud("tjoint"), voxel);
  const poses::SeamClearance free = poses::checkClearance(open, t, bisector, 0, 0, filletPoses);
  EXPECT_TRUE(free.flagged.empty()) << free.nearest;
}

// A 60 mm wall 30 mm beside the web leaves an 18 mm nozzle no angle: steep
// enough to pass over the wall, its rim meets the web. Seen from both ends of
// the gap: from one, its far half hides behind the web, and an unseen wall is
// no obstacle to the check (docs/robot-programs.md).
TEST(TorchClearance, ATallWallHasNoClearingAngle) {
  TorchParams t;
  const poses::ClearanceCloud wall(worldCloud("tjointwall", 0.06, 2), poses::ClearanceCloud::voxelFor(t.clearance));
  const poses::SeamClearance c = poses::checkClearance(wall, t, filletPoses(0, 0), 0, 0, filletPoses);
  std::printf("tall: nearest %.1f mm, %zu flagged; suggested %d: work %.1f, travel %.1f deg, nearest %.1f mm\n",
              c.nearest * 1e3, c.flagged.size(), int(c.suggested), c.work_angle_deg, c.travel_angle_deg,
              c.suggested_nearest * 1e3);
  EXPECT_GE(c.flagged.size(), 20u);
  EXPECT_FALSE(c.suggested);
}

TEST(TorchClearance, NoSuggestionWhenNoAngleInTheLimitsClears) {
  TorchParams t;
  t.work_limits = {-5, 5};
  t.travel_limits = {-5, 5};
  const poses::ClearanceCloud wall(worldCloud("tjointwall"), poses::ClearanceCloud::voxelFor(t.clearance));
  const poses::SeamClearance c = poses::checkClearance(wall, t, filletPoses(0, 0), 0, 0, filletPoses);
  EXPECT_GE(c.flagged.size(), 20u);
  EXPECT_FALSE(c.suggested);
}

TEST(TorchClearance, ATorchThatIsNoSolidIsRefused) {
  TorchParams t;
  t.body_radius = 0.005;  // narrower than the nozzle
  const poses::ClearanceCloud none(PointCloud{}, 0.0025);
  EXPECT_THROW(poses::checkClearance(none, t, {}, 0, 0, {}), Error);
}

}  // namespace
