#pragma once
// What the edge pipeline produces, stage by stage.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/joint_kind.h"
#include "core/oriented_path.h"
#include "edges/cloud_scale.h"
#include "edges/plane_model.h"
#include "edges/voxel_grid.h"

namespace seamline::edges {

// The sensor of each capture, by the capture's index (VoxelGrid::view).
using ViewSensors = std::vector<Eigen::Vector3d>;

struct Plane {
  int id = 0;
  PlaneModel model;  // normal points to free space (the sensor's side)
  // False when the free-space side is a guess: the viewpoint lay on the plane,
  // or (clouds without a viewpoint) the data gave no support to judge it by.
  bool oriented_by_viewpoint = true;
  std::vector<std::uint32_t> voxels;   // indices into the voxel grid
  std::vector<std::uint32_t> inliers;  // indices into the input cloud, full resolution
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  double area = 0;  // m^2, estimated from the voxels
  double rms = 0;   // m, inlier distance to the plane
};

// The fit-up of a seam, m: the root opening (a butt joint's gap), the high-low
// (misalignment of a butt joint's plates), the weld metal already in the root
// (the leg of a bead, tack or fillet weld) and the number of tack welds seen.
struct FitUp {
  double gap = 0, high_low = 0, weld_metal = 0;
  int tacks = 0;
};

struct EdgeLine {
  int id = 0;    // position in the result: concave first, then by length
  int uid = -1;  // identity that survives re-detection (line_identity.h)
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  std::array<int, 2> planes{0, 0};  // plane ids
  double angle_deg = 0;             // between the two oriented normals
  bool concave = false;             // an inside corner: a weld candidate (butt and lap seams too)
  int support = 0;                  // points of the weaker plane near the line
  // What a welder is told (joint_classify.h): the kind of joint, its fit-up and
  // how sure the engine is of the seam (0-1).
  JointKind joint = JointKind::Fillet;
  FitUp fitup;
  double confidence = 0;
  double coverage = 1;  // share of the seam where both planes (or weld metal between them) are seen
  double length() const { return (p1 - p0).norm(); }
};

struct Corner {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::array<int, 3> planes{0, 0, 0};
};

struct CylinderModel {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit
  double radius = 0;
  double axisDistance(const Eigen::Vector3d& p) const { return (p - point).cross(axis).norm(); }
  double surfaceDistance(const Eigen::Vector3d& p) const { return axisDistance(p) - radius; }
  // Unit direction from the axis to p (the outward surface normal there).
  Eigen::Vector3d radial(const Eigen::Vector3d& p) const;
};

struct FoundCylinder {
  int id = 0;
  CylinderModel model;                 // `point` is the axis point nearest the inliers' centroid
  std::vector<std::uint32_t> voxels;   // indices into the voxel grid
  std::vector<std::uint32_t> inliers;  // indices into the cloud, full resolution
  double rms = 0;                      // m, of the inliers' surface distances
  double area = 0;                     // m^2, of the inlier voxels
};

// The seam of a cylinder and a plane, trimmed to where both have points.
struct EdgeCurve {
  int id = 0;
  std::string kind = "circle";                       // "circle" or "ellipse"
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // where the axis meets the plane
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // the cylinder's
  double radius = 0;                                 // the cylinder's
  int plane = 0;                                     // plane id
  int cylinder = 0;                                  // cylinder id
  bool concave = true;                               // the pipe stands on the plane's free side (a fillet)
  std::vector<OrientedPoint> points;                 // every cylinders.curve_step along the curve
  double length() const;
};

// The two big stage outputs, which a re-run from a later stage reuses instead
// of running the pass-through and the voxel grid again (at 10 M points most of
// a result's memory). Copies of a result share one of these, and
// dropRerunData empties it for all of them at once; their next re-run then
// starts from the pass-through (a corners-only one needs none of it) and gives
// what a full run gives.
struct RerunData {
  std::shared_ptr<const CompactIndices> kept;  // indices left by the pass-through, finite
  std::shared_ptr<const VoxelGrid> grid;
  // Frees both for every result sharing this holder (rerunStart then starts
  // its re-runs from the pass-through, but for the corners stage alone).
  void drop() {
    kept.reset();
    grid.reset();
  }
};

// Every stage's output is kept, so that a re-run from any stage starts from
// exactly what a full run would have had there. The two big ones are shared:
// copies of a result (the workbench's undo history, a re-run on a copy) share
// them until a re-run replaces them.
struct EdgeResult {
  bool complete = false;  // every stage has run (rerunEdgePipeline needs it)
  // Set by every run; its members are null once dropped (dropRerunData).
  std::shared_ptr<RerunData> rerun;
  std::size_t kept_points = 0;  // how many points the pass-through kept
  std::size_t voxels = 0;       // the voxel grid's occupied voxels
  CloudScale scale;             // measured on the kept points (pass-through stage)
  DerivedParams derived;        // the values used: the config's, or derived from `scale`
  // No usable viewpoint (a world-frame cloud): free-space sides from the data.
  bool sides_from_data = false;
  std::vector<Plane> raw_planes;          // before merging (for re-running the merge)
  std::vector<Plane> merged_planes;       // after merging, before the full-resolution pass
  std::vector<Plane> planes;              // final, sorted by inlier count, id = position
  std::vector<FoundCylinder> cylinders;   // pipes and round bars (points stage)
  std::vector<EdgeCurve> curves;          // their seams with the planes (points stage)
  std::vector<EdgeLine> candidate_lines;  // after duplicate suppression, before the corner snap
  std::vector<EdgeLine> lines;
  std::vector<Corner> corners;
  int next_line_uid = 0;  // the uid the next new line gets
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  std::vector<std::pair<std::string, double>> timings_ms;  // per stage, in order
  double total_ms = 0;
};

}  // namespace seamline::edges
