// The scenes of real joints: a butt joint with a root gap and high-low, a lap
// joint, a single-bevel groove, a rounded square tube beside a pipe, and a T
// joint with a wall beside it (the torch clearance check).
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "core/angles.h"
#include "sim/scene_build.h"

namespace seamline::sim {

namespace {

using V = Eigen::Vector3d;

double thickness(const SimParams& p, double own) { return p.plate_thickness > 0 ? p.plate_thickness : own; }

// The contact edge of a block's side with the table, when it lies along x (side
// y = `y`, facing `sy`) or along y (side x = `x`, facing `sx`).
TrueEdge contactAlongX(double x0, double x1, double y, double sy) {
  const V up(0, 0, 1);
  return makeEdge({x0, y, 0}, {x1, y, 0}, up, {0, sy, 0}, {0, sy, 0}, up, false);
}
TrueEdge contactAlongY(double y0, double y1, double x, double sx) {
  const V up(0, 0, 1);
  return makeEdge({x, y0, 0}, {x, y1, 0}, up, {sx, 0, 0}, {sx, 0, 0}, up, false);
}

}  // namespace

// Two plates side by side in one plane, `root_gap` apart, the right one's top
// `high_low` higher. The seam is the centre line of the gap, midway between the
// two top edges.
Scene buttJointScene(const SimParams& p) {
  Scene s;
  s.name = "buttjoint";
  const double t = thickness(p, 0.008), g = p.root_gap, h = p.high_low, half = 0.1;
  s.solids.push_back(makeAlignedBox("left plate", {-0.15, -half, 0}, {-g / 2, half, t}));
  s.solids.push_back(makeAlignedBox("right plate", {g / 2, -half, 0}, {0.15, half, t + h}));
  for (auto& so : s.solids) so.albedo = kSteel;
  const V up(0, 0, 1);
  TrueEdge e =
      makeEdge({0, -half, t + h / 2}, {0, half, t + h / 2}, up, {-1, 0, 0}, up, {1, 0, 0}, true, JointKind::Butt);
  e.gap = g;
  e.high_low = h;
  e.o0 = V(0, 0, -h / 2);
  e.o1 = V(0, 0, h / 2);
  e.sample_distance = 0.004 + g / 2;
  s.edges.push_back(e);
  if (p.table) {
    s.edges.push_back(contactAlongY(-half, half, -0.15, -1));
    s.edges.push_back(contactAlongY(-half, half, 0.15, 1));
    for (double sy : {-1.0, 1.0}) {
      s.edges.push_back(contactAlongX(-0.15, -g / 2, sy * half, sy));
      s.edges.push_back(contactAlongX(g / 2, 0.15, sy * half, sy));
    }
  }
  s.target = V(0, 0, t);
  s.base_azimuth_deg = 90;  // along the seam: neither plate hides the other's edge
  return s;
}

// An upper plate lying on a lower one, overhanging it: the seam is where the
// upper plate's edge face meets the lower plate.
Scene lapJointScene(const SimParams& p) {
  Scene s;
  s.name = "lapjoint";
  const double t = thickness(p, 0.008), half = 0.1;
  s.solids.push_back(makeAlignedBox("lower plate", {-0.15, -half, 0}, {0.15, half, t}));
  s.solids.push_back(makeAlignedBox("upper plate", {0, -half, t}, {0.2, half, 2 * t}));
  for (auto& so : s.solids) so.albedo = kSteel;
  const V up(0, 0, 1);
  s.edges.push_back(makeEdge({0, -half, t}, {0, half, t}, up, {-1, 0, 0}, {-1, 0, 0}, up, true, JointKind::Lap));
  if (p.table) {
    s.edges.push_back(contactAlongY(-half, half, -0.15, -1));
    for (double sy : {-1.0, 1.0}) s.edges.push_back(contactAlongX(-0.15, 0.15, sy * half, sy));
  }
  s.target = V(0, 0, t);
  s.base_azimuth_deg = 180;  // from the lower plate's side: the edge face is seen
  return s;
}

// A single-bevel (half-V) groove: the left plate bevelled by `bevel_deg` from
// the vertical down to a sharp root on the right plate's square face.
Scene bevelScene(const SimParams& p) {
  Scene s;
  s.name = "bevel";
  const double t = thickness(p, 0.025), half = 0.1, b = p.bevel_deg * kDeg;
  ConvexSolid left = makeAlignedBox("bevelled plate", {-0.15, -half, 0}, {0.0, half, t});
  left.faces.push_back({V(std::cos(b), 0, std::sin(b)), 0.0});
  ConvexSolid right = makeAlignedBox("square plate", {0.0, -half, 0}, {0.15, half, t});
  left.albedo = right.albedo = kSteel;
  s.solids.push_back(left);
  s.solids.push_back(right);
  s.edges.push_back(makeEdge({0, -half, 0}, {0, half, 0}, {std::cos(b), 0, std::sin(b)}, {-std::sin(b), 0, std::cos(b)},
                             {-1, 0, 0}, {0, 0, 1}, true, JointKind::Groove));
  if (p.table) {
    s.edges.push_back(contactAlongY(-half, half, -0.15, -1));
    s.edges.push_back(contactAlongY(-half, half, 0.15, 1));
    for (double sy : {-1.0, 1.0}) {
      s.edges.push_back(contactAlongX(-0.15, -t * std::tan(b), sy * half, sy));
      s.edges.push_back(contactAlongX(0.0, 0.15, sy * half, sy));
    }
  }
  s.target = V(0, 0, t / 2);
  s.base_azimuth_deg = 180;  // from the bevel's side: the square face is seen
  return s;
}

// A 100 x 100 mm square tube with rounded corners (corner_radius) turned by `turn_deg`
// about the vertical, and a 60.3 mm pipe beside it, on one 400 x 300 x 10 mm
// plate: four straight fillets and a circle.
Scene tubePipeScene(const SimParams& p) {
  Scene s;
  s.name = "tubepipe";
  const double t = 0.010, half = 0.05, r = p.corner_radius, h = 0.15, R = 0.0603 / 2;
  const V plateLo(-0.2, -0.15, 0), plateHi(0.2, 0.15, t);
  s.solids.push_back(makeAlignedBox("plate", plateLo, plateHi));
  const V centre(-0.09, 0, t), pipeAt(0.11, 0, t);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(p.turn_deg * kDeg, V::UnitZ()).toRotationMatrix();
  const double a = half - r;
  const V mid = centre + V(0, 0, h / 2);
  s.solids.push_back(makeBox("tube x", mid, V(half, a, h / 2), turn));
  s.solids.push_back(makeBox("tube y", mid, V(a, half, h / 2), turn));
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      Cylinder c;
      c.name = "tube corner";
      c.base = centre + turn * V(sx * a, sy * a, 0);
      c.axis = V::UnitZ();
      c.length = h;
      c.radius = r;
      s.cylinders.push_back(c);
    }
  Cylinder pipe;
  pipe.name = "pipe";
  pipe.base = pipeAt - V(0, 0, 0.05);
  pipe.axis = V::UnitZ();
  pipe.length = h + 0.05;
  pipe.radius = R;
  s.cylinders.push_back(pipe);
  for (auto& so : s.solids) so.albedo = kSteel;
  for (auto& c : s.cylinders) c.albedo = kSteel;
  const V up(0, 0, 1);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Matrix3d q = turn * Eigen::AngleAxisd(k * M_PI / 2, V::UnitZ()).toRotationMatrix();
    const V out = q * V(1, 0, 0), along = q * V(0, 1, 0);
    s.edges.push_back(
        makeEdge(centre + half * out - a * along, centre + half * out + a * along, up, out, out, up, true));
  }
  TrueCurve curve;
  curve.center = pipeAt;
  curve.radius = R;
  const int n = static_cast<int>(std::ceil(2 * M_PI * R / 0.001));
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * M_PI * k / n;
    const V radial(std::cos(phi), std::sin(phi), 0);
    curve.points.push_back(pipeAt + R * radial);
    curve.n0.push_back(up);
    curve.u0.push_back(radial);
    curve.n1.push_back(radial);
    curve.u1.push_back(up);
  }
  s.curves.push_back(curve);
  if (p.table) addContactEdges(s, plateLo, plateHi);
  s.target = V(0.01, 0, 0.05);
  s.base_azimuth_deg = -90;
  return s;
}

// A T joint with a wall standing on the base plate 30 mm beside the web's +y
// face (the clearance check's scene: the torch held on the bisector of that
// fillet meets the wall). The seams are the web's two fillets and the wall's two.
Scene tJointWallScene(const SimParams& p) {
  Scene s;
  s.name = "tjointwall";
  const double t = 0.010, web = thickness(p, 0.010), gap = 0.030, wall_t = 0.010, wall_h = p.wall_height;
  const V baseLo(-0.15, -0.10, 0), baseHi(0.15, 0.10, t);
  const double wall0 = web / 2 + gap, wall1 = wall0 + wall_t;
  s.solids.push_back(makeAlignedBox("base plate", baseLo, baseHi));
  s.solids.push_back(makeAlignedBox("web plate", {-0.12, -web / 2, t}, {0.12, web / 2, t + 0.10}));
  s.solids.push_back(makeAlignedBox("wall", {-0.12, wall0, t}, {0.12, wall1, t + wall_h}));
  for (auto& so : s.solids) so.albedo = kSteel;
  const V up(0, 0, 1);
  for (const auto& [y, side] : {std::pair{-web / 2, -1.0}, {web / 2, 1.0}, {wall0, -1.0}, {wall1, 1.0}})
    s.edges.push_back(makeEdge({-0.12, y, t}, {0.12, y, t}, up, {0, side, 0}, {0, side, 0}, up, true));
  if (p.table) {
    const V lo = baseLo, hi = baseHi;
    s.edges.push_back(makeEdge({lo.x(), hi.y(), 0}, {hi.x(), hi.y(), 0}, up, {0, 1, 0}, {0, 1, 0}, up, false));
    s.edges.push_back(makeEdge({lo.x(), lo.y(), 0}, {hi.x(), lo.y(), 0}, up, {0, -1, 0}, {0, -1, 0}, up, false));
    s.edges.push_back(makeEdge({hi.x(), lo.y(), 0}, {hi.x(), hi.y(), 0}, up, {1, 0, 0}, {1, 0, 0}, up, false));
    s.edges.push_back(makeEdge({lo.x(), lo.y(), 0}, {lo.x(), hi.y(), 0}, up, {-1, 0, 0}, {-1, 0, 0}, up, false));
  }
  s.target = V(0, web / 2 + gap / 2, 0.03);
  s.base_azimuth_deg = 0;  // along the seams: both faces of the gap are seen
  return s;
}

}  // namespace seamline::sim
