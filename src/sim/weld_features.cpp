#include "sim/weld_features.h"

#include <algorithm>
#include <cmath>

#include "sim/scene_build.h"

namespace seamline::sim {

namespace {

using V = Eigen::Vector3d;

V unitAlong(const TrueEdge& e) { return (e.p1 - e.p0).normalized(); }

// Where a point at `d` from both faces lies: along the bisector of the faces' in-face directions.
V offBothFaces(const TrueEdge& e, double d) {
  const V b = (e.u0 + e.u1).normalized();
  return (d / b.dot(e.n0)) * b;
}

// The prism in front of both faces, cut by the plane through the points `leg0`
// and `leg1` from the root along them, between the seam's ends.
ConvexSolid cornerPrism(const TrueEdge& e, double leg0, double leg1) {
  ConvexSolid s;
  s.name = "weld";
  const V dir = unitAlong(e);
  s.faces.push_back({-e.n0, -e.n0.dot(e.p0)});
  s.faces.push_back({-e.n1, -e.n1.dot(e.p0)});
  const V a = e.p0 + leg0 * e.u0, b = e.p0 + leg1 * e.u1;
  V m = dir.cross(b - a).normalized();
  if (m.dot(e.u0 + e.u1) < 0) m = -m;
  s.faces.push_back({m, m.dot(a)});
  s.faces.push_back({-dir, -dir.dot(e.p0)});
  s.faces.push_back({dir, dir.dot(e.p1)});
  return s;
}

}  // namespace

Capsule beadAlong(const TrueEdge& e, const V& from, const V& to, double leg) {
  Capsule c;
  c.name = "bead";
  c.radius = leg / 1.4;
  const V off = offBothFaces(e, 0.6 * c.radius);
  const V dir = (to - from).normalized();
  // The rounded ends stay within from-to.
  const double len = (to - from).norm();
  const double inset = std::min(c.radius, 0.5 * len - 1e-4);
  c.a = from + inset * dir + off;
  c.b = to - inset * dir + off;
  c.albedo = kWeldMetal;
  return c;
}

ConvexSolid filletWeld(const TrueEdge& e, double leg) {
  ConvexSolid s = cornerPrism(e, leg, leg);
  s.name = "fillet weld";
  s.albedo = kWeldMetal;
  return s;
}

CarvedSolid rootRadius(const TrueEdge& e, double radius, double& tangent) {
  const V axisPoint = e.p0 + offBothFaces(e, radius);
  const V rel = axisPoint - e.p0;
  const double t0 = rel.dot(e.u0), t1 = rel.dot(e.u1);
  tangent = std::max(t0, t1);
  CarvedSolid c;
  c.solid = cornerPrism(e, t0, t1);
  c.solid.name = "root radius";
  c.solid.albedo = kSteel;
  c.cuts.push_back(RoundCut{axisPoint, unitAlong(e), radius});
  return c;
}

void addRootFeatures(Scene& s, const SimParams& p) {
  const bool radius = p.root_radius > 0 && s.name == "tjoint";
  if (p.weld == WeldKind::None && !radius) return;
  for (TrueEdge& e : s.edges) {
    if (!e.seam || (e.joint != JointKind::Fillet && e.joint != JointKind::Lap)) continue;
    double cover = 0;  // how far from the root the faces are hidden
    if (radius) {
      double tangent = 0;
      s.carved.push_back(rootRadius(e, p.root_radius, tangent));
      cover = tangent;
    }
    const double leg = p.weld_size;
    switch (p.weld) {
      case WeldKind::None: break;
      case WeldKind::Bead: s.capsules.push_back(beadAlong(e, e.p0, e.p1, leg)); break;
      case WeldKind::Fillet: s.solids.push_back(filletWeld(e, leg)); break;
      case WeldKind::Tacks: {
        // Tacks near both ends and every pitch between (as a shop places them).
        const double len = (e.p1 - e.p0).norm(), half = 0.5 * p.tack_length;
        const V dir = unitAlong(e);
        const int n = std::max(1, static_cast<int>(std::floor((len - p.tack_length - 0.02) / p.tack_pitch)) + 1);
        const double span = (n - 1) * p.tack_pitch, first = 0.5 * (len - span);
        for (int k = 0; k < n; ++k) {
          const V c = e.p0 + (first + k * p.tack_pitch) * dir;
          s.capsules.push_back(beadAlong(e, c - half * dir, c + half * dir, leg));
        }
        e.tacks = n;
        break;
      }
    }
    if (p.weld != WeldKind::None) {
      e.weld_metal = leg;
      cover = std::max(cover, leg);  // between tacks too: the seam is one line through them
    }
    e.sample_distance = std::max(e.sample_distance, cover + 0.002);
  }
}

}  // namespace seamline::sim
