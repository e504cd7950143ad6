#include "sim/scenes.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "sim/scene_build.h"
#include "sim/weld_features.h"

namespace seamline::sim {

namespace {

using V = Eigen::Vector3d;

// The web is `web_t` thick (the base plate stays 10 mm) and stands `gap` above
// the base (a root opening; beyond 5 mm, which the codes accept, it is no joint
// and has no seam in the truth).
Scene tJoint(bool table, double web_t, double gap) {
  Scene s;
  s.name = "tjoint";
  const double t = 0.010;  // base plate thickness
  const V baseLo(-0.15, -0.10, 0), baseHi(0.15, 0.10, t);
  s.solids.push_back(makeAlignedBox("base plate", baseLo, baseHi));
  s.solids.push_back(makeAlignedBox("web plate", {-0.12, -web_t / 2, t + gap}, {0.12, web_t / 2, t + gap + 0.10}));
  for (auto& so : s.solids) so.albedo = kSteel;
  const V up(0, 0, 1);
  if (gap <= 0.005)
    for (double side : {1.0, -1.0}) {
      TrueEdge e =
          makeEdge({-0.12, side * web_t / 2, t}, {0.12, side * web_t / 2, t}, up, {0, side, 0}, {0, side, 0}, up, true);
      e.gap = gap;
      e.o1 = V(0, 0, gap);
      s.edges.push_back(e);
    }
  if (table) addContactEdges(s, baseLo, baseHi);
  s.target = V(0, 0, 0.03);
  s.base_azimuth_deg = 90;
  return s;
}

Scene insideCorner(bool table) {
  Scene s;
  s.name = "corner";
  const double t = 0.010, h = 0.20;
  const V floorLo(-0.15, -0.15, 0), floorHi(0.15, 0.15, t);
  s.solids.push_back(makeAlignedBox("floor plate", floorLo, floorHi));
  s.solids.push_back(makeAlignedBox("back wall", {-0.15, 0.15 - t, t}, {0.15, 0.15, t + h}));
  s.solids.push_back(makeAlignedBox("side wall", {-0.15, -0.15, t}, {-0.15 + t, 0.15 - t, t + h}));
  for (auto& so : s.solids) so.albedo = kSteel;
  const V up(0, 0, 1);
  const double xw = -0.15 + t, yw = 0.15 - t;
  const JointKind corner = JointKind::InsideCorner;
  s.edges.push_back(makeEdge({xw, yw, t}, {0.15, yw, t}, up, {0, -1, 0}, {0, -1, 0}, up, true, corner));
  s.edges.push_back(makeEdge({xw, -0.15, t}, {xw, yw, t}, up, {1, 0, 0}, {1, 0, 0}, up, true, corner));
  s.edges.push_back(makeEdge({xw, yw, t}, {xw, yw, t + h}, {0, -1, 0}, {1, 0, 0}, {1, 0, 0}, {0, -1, 0}, true, corner));
  s.corners.push_back({xw, yw, t});
  if (table) addContactEdges(s, floorLo, floorHi);
  s.target = V(0, 0, 0.06);
  s.base_azimuth_deg = -45;
  return s;
}

Scene boxPart(bool table) {
  Scene s;
  s.name = "box";
  const V lo(-0.10, -0.075, 0), hi(0.10, 0.075, 0.10);
  s.solids.push_back(makeAlignedBox("box", lo, hi));
  s.solids.back().albedo = kSteel;
  if (table) addContactEdges(s, lo, hi);
  s.target = V(0, 0, 0.05);
  s.base_azimuth_deg = 30;
  return s;
}

Scene vGroove(bool table, const Rgb& marker) {
  Scene s;
  s.name = "vgroove";
  const double t = 0.012, half = 0.125, w = 0.15;
  const double tanb = std::tan(30.0 * M_PI / 180.0);  // bevel 30 deg from vertical: a 60 deg V
  ConvexSolid left = makeAlignedBox("left plate", {-w, -half, 0}, {0.05, half, t});
  left.faces.push_back({V(1, 0, tanb).normalized(), 0.0});
  ConvexSolid right = makeAlignedBox("right plate", {-0.05, -half, 0}, {w, half, t});
  right.faces.push_back({V(-1, 0, tanb).normalized(), 0.0});
  left.albedo = right.albedo = kSteel;
  s.solids.push_back(left);
  s.solids.push_back(right);
  s.edges.push_back(makeEdge({0, -half, 0}, {0, half, 0}, {1, 0, tanb}, {-tanb, 0, 1}, {-1, 0, tanb}, {tanb, 0, 1},
                             true, JointKind::Groove));
  // The seam drawn into the groove: the pen inks both bevels near the root.
  Marker m;
  m.albedo = marker;
  m.min_facing = 0.3;
  for (double y = -0.1; y <= 0.1 + 1e-9; y += 0.0005) m.centreline.push_back(V(0, y, 0));
  s.markers.push_back(m);
  if (table) {
    const V up(0, 0, 1);
    s.edges.push_back(makeEdge({-w, -half, 0}, {-w, half, 0}, up, {-1, 0, 0}, {-1, 0, 0}, up, false));
    s.edges.push_back(makeEdge({w, -half, 0}, {w, half, 0}, up, {1, 0, 0}, {1, 0, 0}, up, false));
    for (double sy : {-1.0, 1.0}) {
      s.edges.push_back(makeEdge({-w, sy * half, 0}, {0, sy * half, 0}, up, {0, sy, 0}, {0, sy, 0}, up, false));
      s.edges.push_back(makeEdge({0, sy * half, 0}, {w, sy * half, 0}, up, {0, sy, 0}, {0, sy, 0}, up, false));
    }
  }
  s.target = V(0, 0, 0.0);
  s.base_azimuth_deg = 90;
  return s;
}

// A 200 mm straight butt joint of two 8 mm plates, tilted 3 deg about the seam's
// normal direction, the marker drawn along the joint.
Scene buttJoint(bool table, const Rgb& marker) {
  Scene s;
  s.name = "butt";
  const double tilt = 3.0 * M_PI / 180.0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, V::UnitX()).toRotationMatrix();
  const double t = 0.008;
  for (double side : {-1.0, 1.0}) {
    ConvexSolid plate =
        makeBox(side < 0 ? "left plate" : "right plate", R * V(side * 0.0505, 0, t / 2), V(0.05, 0.13, t / 2), R);
    plate.albedo = kDarkSteel;
    s.solids.push_back(plate);
  }
  Marker m;
  m.albedo = marker;
  m.up = R * V::UnitZ();
  for (double y = -0.1; y <= 0.1 + 1e-9; y += 0.0005) m.centreline.push_back(R * V(0, y, t));
  s.markers.push_back(m);
  (void)table;
  s.target = R * V(0, 0, t);
  s.base_azimuth_deg = 0;
  return s;
}

// A U-shaped marker on a flat plate: two 120 mm legs 60 mm apart and a half
// circle; a path that turns back on itself.
Scene uSweep(bool table, const Rgb& marker) {
  Scene s;
  s.name = "usweep";
  const double t = 0.008;
  ConvexSolid plate = makeAlignedBox("plate", {-0.12, -0.12, 0}, {0.12, 0.12, t});
  plate.albedo = kDarkSteel;
  s.solids.push_back(plate);
  Marker m;
  m.albedo = marker;
  const double r = 0.03, leg = 0.12, y0 = -0.06;
  for (double y = y0 + leg; y >= y0; y -= 0.0005) m.centreline.push_back(V(-r, y, t));
  for (double a = M_PI; a <= 2 * M_PI + 1e-9; a += 0.0005 / r)
    m.centreline.push_back(V(r * std::cos(a), y0 + r * std::sin(a), t));
  for (double y = y0; y <= y0 + leg + 1e-9; y += 0.0005) m.centreline.push_back(V(r, y, t));
  s.markers.push_back(m);
  (void)table;
  s.target = V(0, 0, t);
  s.base_azimuth_deg = -90;
  return s;
}

// A closed loop: a 50 mm radius circle drawn on a flat plate.
Scene loopSeam(bool table, const Rgb& marker) {
  Scene s;
  s.name = "loop";
  const double t = 0.008, r = 0.05;
  ConvexSolid plate = makeAlignedBox("plate", {-0.1, -0.1, 0}, {0.1, 0.1, t});
  plate.albedo = kDarkSteel;
  s.solids.push_back(plate);
  Marker m;
  m.albedo = marker;
  for (double a = 0; a <= 2 * M_PI + 1e-9; a += 0.0005 / r)
    m.centreline.push_back(V(r * std::cos(a), r * std::sin(a), t));
  s.markers.push_back(m);
  (void)table;
  s.target = V(0, 0, t);
  s.base_azimuth_deg = -90;
  return s;
}

// A 100 mm steel tube lying on the table with a wavy marker line along its top:
// a curved seam on a cylindrical surface.
Scene tube(bool table, const Rgb& marker) {
  Scene s;
  s.name = "tube";
  const double R = 0.05;
  Cylinder c;
  c.name = "tube";
  c.base = V(-0.15, 0, R);
  c.axis = V::UnitX();
  c.length = 0.3;
  c.radius = R;
  c.albedo = kDarkSteel;
  s.cylinders.push_back(c);
  Marker m;
  m.albedo = marker;
  // theta(x) = 0.35 sin(2 pi x / 0.15) around the top: 20 deg either side.
  for (double x = -0.09; x <= 0.09 + 1e-9; x += 0.0005) {
    const double th = 0.35 * std::sin(2 * M_PI * x / 0.15);
    m.centreline.push_back(V(x, R * std::sin(th), R + R * std::cos(th)));
  }
  s.markers.push_back(m);
  (void)table;
  s.target = V(0, 0, 2 * R);
  s.base_azimuth_deg = -90;
  return s;
}

// A 60.3 mm pipe (DN 50) standing on a 300 x 300 x 10 mm plate, tilted by
// `tilt_deg` about the x axis: the pipe-to-plate fillet is a circle (an ellipse
// when tilted). The pipe goes 50 mm into the plate so that its end is hidden.
Scene pipeOnPlate(bool table, double tilt_deg) {
  Scene s;
  s.name = "pipe";
  const double t = 0.010, R = 0.0603 / 2, L = 0.15;
  const V plateLo(-0.15, -0.15, 0), plateHi(0.15, 0.15, t);
  s.solids.push_back(makeAlignedBox("plate", plateLo, plateHi));
  s.solids.back().albedo = kSteel;
  const double tilt = tilt_deg * M_PI / 180.0;
  const V axis = Eigen::AngleAxisd(tilt, V::UnitX()) * V::UnitZ();
  const V center(0, 0, t);
  Cylinder c;
  c.name = "pipe";
  c.base = center - 0.05 * axis;
  c.axis = axis;
  c.length = L + 0.05;
  c.radius = R;
  c.albedo = kSteel;
  s.cylinders.push_back(c);
  TrueCurve curve;
  curve.center = center;
  curve.axis = axis;
  curve.radius = R;
  const V e1 = V::UnitX(), e2 = axis.cross(e1);
  const V up(0, 0, 1);
  // Angle steps of about 1 mm on the plate (the ellipse is longer than the circle).
  const int n = static_cast<int>(std::ceil(2 * M_PI * R / std::cos(tilt) / 0.001));
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * M_PI * k / n;
    const V radial = std::cos(phi) * e1 + std::sin(phi) * e2;
    const V q = center + R * radial;
    const V p = q + ((t - q.z()) / axis.z()) * axis;  // along the pipe's surface line onto the plate
    curve.points.push_back(p);
    // On the plate, away from the pipe: the projection of the pipe's outward normal.
    curve.n0.push_back(up);
    curve.u0.push_back((radial - radial.dot(up) * up).normalized());
    curve.n1.push_back(radial);
    curve.u1.push_back(axis);
  }
  s.curves.push_back(curve);
  if (table) addContactEdges(s, plateLo, plateHi);
  s.target = V(0, 0, 0.05);
  s.base_azimuth_deg = -90;
  return s;
}

// A 100 x 100 mm square tube with rounded corners (8 mm outer radius), 150 mm
// high, standing on a 300 x 300 x 10 mm plate: four straight fillet seams
// where its faces meet the plate (the corners' arcs are not seams of the truth).
Scene squareTube(bool table) {
  Scene s;
  s.name = "squaretube";
  const double t = 0.010, half = 0.05, r = 0.008, h = 0.15;
  const V plateLo(-0.15, -0.15, 0), plateHi(0.15, 0.15, t);
  s.solids.push_back(makeAlignedBox("plate", plateLo, plateHi));
  s.solids.push_back(makeAlignedBox("tube x", {-half, -(half - r), t}, {half, half - r, t + h}));
  s.solids.push_back(makeAlignedBox("tube y", {-(half - r), -half, t}, {half - r, half, t + h}));
  for (auto& so : s.solids) so.albedo = kSteel;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      Cylinder c;
      c.name = "tube corner";
      c.base = V(sx * (half - r), sy * (half - r), t);
      c.axis = V::UnitZ();
      c.length = h;
      c.radius = r;
      c.albedo = kSteel;
      s.cylinders.push_back(c);
    }
  const V up(0, 0, 1);
  const double a = half - r;
  s.edges.push_back(makeEdge({half, -a, t}, {half, a, t}, up, {1, 0, 0}, {1, 0, 0}, up, true));
  s.edges.push_back(makeEdge({-half, -a, t}, {-half, a, t}, up, {-1, 0, 0}, {-1, 0, 0}, up, true));
  s.edges.push_back(makeEdge({-a, half, t}, {a, half, t}, up, {0, 1, 0}, {0, 1, 0}, up, true));
  s.edges.push_back(makeEdge({-a, -half, t}, {a, -half, t}, up, {0, -1, 0}, {0, -1, 0}, up, true));
  if (table) addContactEdges(s, plateLo, plateHi);
  s.target = V(0, 0, 0.05);
  s.base_azimuth_deg = -45;
  return s;
}

}  // namespace

Rgb markerAlbedo(MarkerColour colour) {
  switch (colour) {
    case MarkerColour::Red: return Rgb{205, 30, 40};
    case MarkerColour::Green: return Rgb{120, 190, 40};  // the thesis' green: hue 30-50 (OpenCV)
    case MarkerColour::Blue: return Rgb{35, 55, 205};
    case MarkerColour::Gold: return Rgb{212, 170, 55};
  }
  return Rgb{205, 30, 40};
}

std::vector<std::string> sceneNames() {
  return {"tjoint", "corner",     "box",       "vgroove",  "butt",  "usweep",   "tube",      "loop",
          "pipe",   "squaretube", "buttjoint", "lapjoint", "bevel", "tubepipe", "tjointwall"};
}

namespace {

Scene buildPart(const std::string& name, const SimParams& p) {
  const Rgb marker = markerAlbedo(p.marker);
  if (name == "tjoint") return tJoint(p.table, p.plate_thickness > 0 ? p.plate_thickness : 0.010, p.root_gap);
  if (name == "corner") return insideCorner(p.table);
  if (name == "box") return boxPart(p.table);
  if (name == "vgroove") return vGroove(p.table, marker);
  if (name == "butt") return buttJoint(p.table, marker);
  if (name == "usweep") return uSweep(p.table, marker);
  if (name == "tube") return tube(p.table, marker);
  if (name == "loop") return loopSeam(p.table, marker);
  if (name == "pipe") return pipeOnPlate(p.table, p.tilt_deg);
  if (name == "squaretube") return squareTube(p.table);
  if (name == "buttjoint") return buttJointScene(p);
  if (name == "lapjoint") return lapJointScene(p);
  if (name == "bevel") return bevelScene(p);
  if (name == "tubepipe") return tubePipeScene(p);
  if (name == "tjointwall") return tJointWallScene(p);
  std::string list;
  for (const auto& n : sceneNames()) list += (list.empty() ? "" : ", ") + n;
  throw Error("unknown scene '" + name + "'; scenes: " + list);
}

}  // namespace

Scene makeScene(const std::string& name, const SimParams& params) {
  Scene s = buildPart(name, params);
  addRootFeatures(s, params);
  if (params.table) {
    ConvexSolid table = makeAlignedBox("table", {-1.5, -1.5, -0.05}, {1.5, 1.5, 0.0});
    table.albedo = kTable;
    s.table_solid = static_cast<int>(s.solids.size());
    s.solids.push_back(table);
  }
  return s;
}

Scene makeScene(const std::string& name, bool with_table, MarkerColour marker, double tilt_deg) {
  SimParams p;
  p.table = with_table;
  p.marker = marker;
  p.tilt_deg = tilt_deg;
  return makeScene(name, p);
}

}  // namespace seamline::sim
