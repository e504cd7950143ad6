#pragma once
// What real parts carry at their roots: weld metal (a root-pass bead along the
// whole seam, tack welds, a finished fillet weld) and a rolled section's concave
// root radius. Each is exact for the ray caster (capsules, convex prisms, prisms
// with a round bar cut out) and updates the seam's truth: the seam stays the
// root line, where the two faces meet.
#include "core/config.h"
#include "sim/scenes.h"

namespace seamline::sim {

// The cross-section of weld metal in the corner of `e`: a round bead whose toes
// lie `leg` from the root along each face (radius leg / 1.4, its axis 0.6 radius
// from each face, so it wets both).
Capsule beadAlong(const TrueEdge& e, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double leg);
// A flat-faced (mitre) fillet weld of `leg` along the whole of `e`.
ConvexSolid filletWeld(const TrueEdge& e, double leg);
// The material of a concave root radius `radius` in the corner of `e`: the
// faces' tangent points and the bar that rounds it; `tangent` gets the distance
// from the root to where the faces begin.
CarvedSolid rootRadius(const TrueEdge& e, double radius, double& tangent);

// Adds `params.weld` to every fillet and lap seam of the scene and, on tjoint,
// `params.root_radius`; the truth gets weld_metal, tacks and what the camera
// must see (beyond the weld metal or the radius).
void addRootFeatures(Scene& scene, const SimParams& params);

}  // namespace seamline::sim
