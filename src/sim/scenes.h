#pragma once
// The mock-ups: T joint, inside corner, box part, V-groove butt joint, each with
// its true edges. World frame: z up, metres; the table top (when present) is z = 0.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/config.h"
#include "core/joint_kind.h"
#include "sim/convex_solid.h"
#include "sim/round_shapes.h"

namespace seamline::sim {

struct TrueEdge {
  Eigen::Vector3d p0, p1;
  // The two faces meeting at the edge: outward normals and in-face directions
  // pointing away from the edge (used to test what the camera sees).
  Eigen::Vector3d n0, n1, u0, u1;
  bool concave = true;
  bool seam = true;  // a weld seam of the part (false: the part resting on the table)
  // What a welder is told about it: the joint and its fit-up (m); `tacks` counts tack welds.
  JointKind joint = JointKind::Fillet;
  double gap = 0, high_low = 0, weld_metal = 0;
  int tacks = 0;
  // What the camera must see of each face to see the seam: a point this far from
  // the edge along u0 (u1), moved by o0 (o1) (a butt joint's plates lie at two
  // heights; weld metal covers the first millimetres).
  double sample_distance = 0.004;
  Eigen::Vector3d o0 = Eigen::Vector3d::Zero(), o1 = Eigen::Vector3d::Zero();
};

// A curved seam: where a pipe meets a plate (a circle, an ellipse when the pipe
// is tilted), sampled every millimetre, with the two surfaces at each sample
// (outward normals and in-face directions away from the seam, as for edges).
struct TrueCurve {
  std::vector<Eigen::Vector3d> points, n0, u0, n1, u1;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // where the axis meets the plate
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // the pipe's
  double radius = 0;
};

// A seam drawn on the part with a marker: every surface point within width/2 of
// the centreline (a dense polyline on the surface) takes the marker's colour.
struct Marker {
  std::vector<Eigen::Vector3d> centreline;
  double width = 0.005;  // m
  // The direction the pen is drawn from: faces turned away from it (the walls of
  // a butt gap) take no ink.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double min_facing = 0.5;  // cos of the steepest face the pen still inks (0.3: into a 60 deg V)
  Rgb albedo{200, 30, 35};
};

struct Scene {
  std::string name;
  std::vector<ConvexSolid> solids;
  std::vector<Cylinder> cylinders;
  std::vector<Capsule> capsules;    // weld beads and tacks
  std::vector<CarvedSolid> carved;  // concave root radii and fillet welds
  int table_solid = -1;             // index of the table among `solids` (not bright metal), -1 without one
  std::vector<Marker> markers;
  std::vector<TrueEdge> edges;
  std::vector<TrueCurve> curves;
  std::vector<Eigen::Vector3d> corners;              // where three faces meet in an inside corner
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // where the camera looks
  double base_azimuth_deg = 0;                       // the azimuth from which the seams are best seen
};

// Names accepted by makeScene and `seamline-cli generate`.
std::vector<std::string> sceneNames();
// Throws Error for an unknown name. `marker` colours the marked scenes
// (butt, usweep, tube, loop, vgroove); `tilt_deg` tilts the pipe of `pipe`.
Scene makeScene(const std::string& name, bool with_table, MarkerColour marker = MarkerColour::Red,
                double tilt_deg = 0.0);
// The scene of `name` with everything of `params` that shapes it: the marker,
// the pipe's tilt, the plates' thickness, weld metal, root radius, gap,
// high-low, bevel and the tube's turn (docs/simulator.md).
Scene makeScene(const std::string& name, const SimParams& params);
// The marker colours of the thesis on dark steel.
Rgb markerAlbedo(MarkerColour colour);

}  // namespace seamline::sim
