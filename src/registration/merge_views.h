#pragma once
// One part scanned from several robot poses (eye-in-hand): every capture, in its
// camera frame, is moved into the robot base by its flange pose and the
// hand-eye transform (base = flange * hand_eye * camera); optionally the views
// are then aligned on their overlap by point-to-plane ICP (icp.h), the first
// view staying where its flange pose put it. The merged cloud keeps each
// capture's sensor position per point range (PointCloud::views), so the edge
// pipeline orients every plane by the sensor that saw it.
//
// Plain structs in and out, a Progress* for cancel: the CLI and (later) a
// workbench job call the same function.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "core/progress.h"
#include "core/types.h"
#include "registration/icp.h"

namespace seamline::registration {

struct MergeOptions {
  bool refine = false;    // align the views by ICP over their overlap
  double voxel_size = 0;  // m: the ICP's surface samples; 0 = 3 x the views' point spacing, at least 2 mm
  int rounds = 2;         // passes over the views, each moving every view but the first onto the others
  IcpOptions icp;
};

struct ViewReport {
  Eigen::Isometry3d sensor_pose = Eigen::Isometry3d::Identity();  // the camera in the base, corrected
  // The refinement's correction, in the base: corrected = correction * uncorrected.
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
  double correction_translation = 0;  // m: how far it moves the view's centroid
  double correction_rotation_deg = 0;
  std::size_t points = 0;                                // finite points of the capture
  std::size_t overlap = 0;                               // surface samples matched to the other views (after)
  double overlap_rms_before = 0, overlap_rms_after = 0;  // m, point-to-plane over the overlap
  int constrained = 0;                                   // directions (of 6) the overlap constrains
  // The others, in the base: the view was not moved along / turned about them.
  std::vector<Eigen::Vector3d> free_translations, free_rotations;
  bool refined = false;  // false: left where its flange pose put it
};

struct MergeResult {
  PointCloud cloud;  // the robot base frame, unorganized, one View per capture
  std::vector<ViewReport> views;
  double overlap_rms_before = 0, overlap_rms_after = 0;  // m, every view against the others
  double voxel_size = 0;                                 // m, used by the refinement
  std::vector<std::string> warnings;
};

// `clouds[k]` was captured at flange pose `flange[k]` (the flange in the base).
// Throws Error when the counts differ, a cloud has no finite point or already
// holds several views; CancelledError through `progress`.
MergeResult mergeViews(const std::vector<PointCloud>& clouds, const std::vector<Eigen::Isometry3d>& flange,
                       const Eigen::Isometry3d& hand_eye, const MergeOptions& options, Progress* progress = nullptr);

}  // namespace seamline::registration
