// The simulator's real parts (issue 22, deliverable 1): weld metal, root radii,
// thin plates, butt and lap joints, bevels, a turned square tube beside a pipe;
// each exact for the ray caster and with its truth.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.h"
#include "sim/multi_view.h"
#include "sim/round_shapes.h"
#include "sim/scenes.h"
#include "sim/simulator.h"
#include "sim/weld_features.h"

namespace seamline {
namespace {

using V = Eigen::Vector3d;

double distanceToLine(const V& q, const V& a, const V& b) {
  const V d = (b - a).normalized();
  const V r = q - a;
  return (r - r.dot(d) * d).norm();
}

// One noise-free capture in the world frame (z up, table at z = 0).
sim::MultiViewOutput world(const std::string& scene, SimParams p) {
  p.sensor = SensorKind::Ideal;
  p.width = 320;
  p.height = 240;
  p.focal_px = 525.0 / 2;
  return sim::simulateViews(scene, p);
}

// The points of `cloud` within `band` of the line a-b (and between its ends).
std::vector<V> near(const PointCloud& cloud, const V& a, const V& b, double band) {
  std::vector<V> out;
  const V d = (b - a).normalized();
  for (const auto& q : cloud.points) {
    if (!isFinite(q)) continue;
    const V p = q.cast<double>();
    const double s = (p - a).dot(d);
    if (s < 0 || s > (b - a).norm()) continue;
    if (distanceToLine(p, a, b) < band) out.push_back(p);
  }
  return out;
}

TEST(RoundShapes, CapsuleHitsItsSideAndItsRoundEndsExactly) {
  sim::Capsule c;
  c.a = V(0, 0, 0);
  c.b = V(1, 0, 0);
  c.radius = 0.1;
  sim::RayHit hit;
  ASSERT_TRUE(sim::intersect(c, V(0.5, 0, 5), V(0, 0, -1), 0, hit));
  EXPECT_NEAR(hit.t, 4.9, 1e-12);
  EXPECT_TRUE(hit.normal.isApprox(V(0, 0, 1)));
  // Beyond b, within the hemisphere: a sphere hit.
  ASSERT_TRUE(sim::intersect(c, V(1.05, 0, 5), V(0, 0, -1), 0, hit));
  EXPECT_NEAR(hit.t, 5 - std::sqrt(0.01 - 0.0025), 1e-12);
  EXPECT_FALSE(sim::intersect(c, V(1.2, 0, 5), V(0, 0, -1), 0, hit));
  EXPECT_FALSE(sim::intersect(c, V(-0.2, 0, 5), V(0, 0, -1), 0, hit));
}

TEST(RoundShapes, CarvedSolidShowsTheCutAsAConcaveSurface) {
  // A unit box with a bar of radius 0.5 along y through its top corner (1, ., 1).
  sim::CarvedSolid s;
  s.solid = sim::makeAlignedBox("b", V(0, -1, 0), V(1, 1, 1));
  s.cuts.push_back(sim::RoundCut{V(1, 0, 1), V(0, 1, 0), 0.5});
  sim::RayHit hit;
  // Straight down at x = 0.8: the cut's surface at z = 1 - sqrt(0.25 - 0.04).
  ASSERT_TRUE(sim::intersect(s, V(0.8, 0, 5), V(0, 0, -1), 0, hit));
  EXPECT_NEAR(hit.t, 4 + std::sqrt(0.25 - 0.04), 1e-12);
  const V p = V(0.8, 0, 5) + hit.t * V(0, 0, -1);
  EXPECT_TRUE(hit.normal.isApprox((V(1, 0, 1) - p).normalized(), 1e-12)) << "the normal faces the bar's axis";
  // Away from the cut: the box's top.
  ASSERT_TRUE(sim::intersect(s, V(0.2, 0, 5), V(0, 0, -1), 0, hit));
  EXPECT_NEAR(hit.t, 4.0, 1e-12);
  // Through the cut's empty part and out of the box's side: no hit.
  EXPECT_FALSE(sim::intersect(s, V(0.95, 0, 5), V(0, 0, -1), 1e-9, hit) && hit.t < 4.0);
}

TEST(RealParts, RootBeadFillsTheRootAndKeepsTheRootLineAsTruth) {
  SimParams p;
  p.seed = 3;
  const auto bare = world("tjoint", p);
  p.weld = WeldKind::Bead;
  p.weld_size = 0.008;
  const auto bead = world("tjoint", p);
  const sim::TruthEdge& e = bead.truth.edges[0];
  ASSERT_TRUE(e.seam);
  EXPECT_NEAR(e.p0.z(), 0.010, 1e-9) << "the seam stays the root line, on the base plate";
  EXPECT_NEAR(e.weld_metal, 0.008, 1e-12);
  EXPECT_GT(e.visible_fraction, 0.9);
  const V a = bare.truth.edges[0].full_p0 + V(0.02, 0, 0), b = bare.truth.edges[0].full_p1 - V(0.02, 0, 0);
  // Without the bead the camera sees the corner; with it nothing lies within
  // 6 mm of the root, and the bead's surface (off both faces) is seen.
  EXPECT_GT(near(bare.clouds[0], a, b, 0.003).size(), 50u);
  EXPECT_EQ(near(bead.clouds[0], a, b, 0.006).size(), 0u);
  int onBead = 0;
  for (const V& q : near(bead.clouds[0], a, b, 0.012)) onBead += q.z() > 0.0105 && q.y() > 0.0055;
  EXPECT_GT(onBead, 100);
}

TEST(RealParts, TackWeldsComeEveryPitchAndLeaveTheRootBareBetween) {
  SimParams p;
  p.seed = 4;
  p.weld = WeldKind::Tacks;
  p.weld_size = 0.006;
  p.tack_length = 0.02;
  p.tack_pitch = 0.1;
  const auto out = world("tjoint", p);
  const sim::TruthEdge& e = out.truth.edges[0];
  EXPECT_EQ(e.tacks, 3) << "a 240 mm seam: tacks near both ends and one between";
  // Points within 2 mm of the root: along the seam, present between the tacks
  // and absent at them (the tacks sit at -100, 0 and +100 mm).
  auto rootPoints = [&](double x0, double x1) {
    return near(out.clouds[0], V(x0, e.full_p0.y(), e.full_p0.z()), V(x1, e.full_p0.y(), e.full_p0.z()), 0.002).size();
  };
  EXPECT_EQ(rootPoints(-0.005, 0.005), 0u);
  EXPECT_EQ(rootPoints(0.095, 0.105), 0u);
  EXPECT_GT(rootPoints(0.04, 0.06), 5u);
  EXPECT_GT(rootPoints(-0.06, -0.04), 5u);
}

TEST(RealParts, RootRadiusIsAConcaveArcTangentToBothFaces) {
  SimParams p;
  p.root_radius = 0.012;
  const auto out = world("tjoint", p);
  const sim::TruthEdge& e = out.truth.edges[0];
  // The seen face at y = +5 mm: the arc's axis 12 mm from the web and the base.
  const V axis0(-0.1, 0.005 + 0.012, 0.010 + 0.012), axis1(0.1, 0.005 + 0.012, 0.010 + 0.012);
  int onArc = 0;
  for (const auto& q : out.clouds[0].points) {
    if (!isFinite(q)) continue;
    const V c = q.cast<double>();
    if (std::abs(c.x()) > 0.1 || c.y() < 0.005 + 1e-4 || c.y() > 0.017 - 1e-4 || c.z() > 0.022 - 1e-4 || c.z() < 0.0101)
      continue;
    EXPECT_NEAR(distanceToLine(c, axis0, axis1), 0.012, 1e-6);
    ++onArc;
  }
  EXPECT_GT(onArc, 100);
  EXPECT_NEAR(e.p0.z(), 0.010, 1e-9);
  EXPECT_EQ(e.weld_metal, 0.0) << "a radius is the part's own steel, not weld metal";
}

TEST(RealParts, FilletWeldHasAFlatFaceAtItsLeg) {
  SimParams p;
  p.weld = WeldKind::Fillet;
  p.weld_size = 0.01;
  const auto out = world("tjoint", p);
  // The weld face: y - 0.005 + z - 0.010 = 0.010 on the seen side.
  int onFace = 0;
  for (const auto& q : out.clouds[0].points) {
    if (!isFinite(q)) continue;
    const V c = q.cast<double>();
    if (std::abs(c.x()) > 0.1 || c.y() <= 0.0052 || c.y() >= 0.0148 || c.z() <= 0.0102 || c.z() >= 0.0198) continue;
    EXPECT_NEAR(c.y() - 0.005 + c.z() - 0.010, 0.010, 1e-6);
    ++onFace;
  }
  EXPECT_GT(onFace, 100);
  EXPECT_NEAR(out.truth.edges[0].weld_metal, 0.01, 1e-12);
}

TEST(RealParts, ButtJointGapAndHighLowAreInTheCloudAndTheTruth) {
  SimParams p;
  p.root_gap = 0.003;
  p.high_low = 0.002;
  const auto out = world("buttjoint", p);
  const sim::TruthEdge& e = out.truth.edges[0];
  EXPECT_EQ(e.joint, JointKind::Butt);
  EXPECT_NEAR(e.gap, 0.003, 1e-12);
  EXPECT_NEAR(e.high_low, 0.002, 1e-12);
  EXPECT_NEAR(e.p0.z(), 0.009, 1e-9) << "midway between the two tops";
  EXPECT_GT(e.visible_fraction, 0.9);
  // The plates' tops: the left at 8 mm ends at x = -1.5 mm, the right at 10 mm begins at +1.5 mm.
  double leftEnd = -1, rightStart = 1;
  for (const auto& q : out.clouds[0].points) {
    if (!isFinite(q) || std::abs(q.y()) > 0.08) continue;
    if (std::abs(q.z() - 0.008) < 1e-6 && q.x() < 0) leftEnd = std::max(leftEnd, double(q.x()));
    if (std::abs(q.z() - 0.010) < 1e-6 && q.x() > 0) rightStart = std::min(rightStart, double(q.x()));
  }
  EXPECT_NEAR(leftEnd, -0.0015, 0.0015);
  EXPECT_NEAR(rightStart, 0.0015, 0.0015);
  EXPECT_LE(leftEnd, -0.0015 + 1e-6);
  EXPECT_GE(rightStart, 0.0015 - 1e-6);
}

TEST(RealParts, LapJointBevelAndTubeScenesCarryTheirJoints) {
  SimParams p;
  p.plate_thickness = 0.006;
  const auto lap = world("lapjoint", p);
  EXPECT_EQ(lap.truth.edges[0].joint, JointKind::Lap);
  EXPECT_NEAR(lap.truth.edges[0].p0.z(), 0.006, 1e-9);
  EXPECT_GT(lap.truth.edges[0].visible_fraction, 0.9) << "seen from the lower plate's side";
  p.plate_thickness = 0;
  const auto bevel = world("bevel", p);
  EXPECT_EQ(bevel.truth.edges[0].joint, JointKind::Groove);
  EXPECT_GT(bevel.truth.edges[0].visible_fraction, 0.9);
  // Points on the 45 deg bevel: x = -z.
  int onBevel = 0;
  for (const auto& q : bevel.clouds[0].points)
    if (isFinite(q) && q.x() < -0.001 && q.x() > -0.019 && q.z() > 0.001 && q.z() < 0.019 && std::abs(q.y()) < 0.09) {
      EXPECT_NEAR(q.x() + q.z(), 0.0, 1e-5);
      ++onBevel;
    }
  EXPECT_GT(onBevel, 100);
  // The tube turned by 30 deg: its fillets turn with it; the pipe's circle stays.
  p.turn_deg = 30;
  const sim::Scene tube = sim::makeScene("tubepipe", p);
  ASSERT_EQ(tube.curves.size(), 1u);
  int fillets = 0;
  for (const auto& e : tube.edges) {
    if (!e.seam) continue;
    ++fillets;
    const V d = (e.p1 - e.p0).normalized();
    const double a = std::fmod(std::atan2(d.y(), d.x()) * 180 / M_PI + 360, 90.0);
    EXPECT_NEAR(a, 30.0, 1e-9);
  }
  EXPECT_EQ(fillets, 4);
}

}  // namespace
}  // namespace seamline
