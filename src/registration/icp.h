#pragma once
// Point-to-plane ICP over surface samples (voxel centroids with normals): the
// rigid correction that moves a source view onto a target (the other views)
// where they overlap. Correspondences are the nearest target sample within a
// distance that shrinks from `max_distance` to `final_distance`, whose normal
// faces the same side as the source's (so the two faces of a thin plate, seen
// from opposite sides, are never matched); residuals are Huber-weighted; the
// 6x6 system is damped, so directions the overlap does not constrain (one
// plane alone leaves three free) do not move.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

#include "registration/surface_samples.h"

namespace seamline::registration {

struct IcpOptions {
  double max_distance = 0.02;   // m: the first correspondences' reach (the misplacement it can undo)
  double final_distance = 0.0;  // m: the last ones'; 0 = 3 voxels
  double max_normal_angle_deg = 30;
  int max_iterations = 40;
  std::size_t max_source_samples = 6000;  // an even subset of a bigger view
  std::size_t min_correspondences = 100;
};

struct IcpResult {
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();  // target = correction * source
  int iterations = 0;
  std::size_t correspondences = 0;       // at the end, within final_distance
  double rms_before = 0, rms_after = 0;  // m, point-to-plane, within final_distance
  int constrained = 0;                   // directions (of 6) the overlap constrains
  // The others (unit vectors in the samples' frame): moving along, turning about.
  std::vector<Eigen::Vector3d> free_translations, free_rotations;
  bool enough_overlap = false;  // false: correction left at the identity
};

// `voxel` is the samples' voxel size (for the default final distance).
IcpResult alignPointToPlane(const SurfaceSamples& source, const SurfaceSamples& target, double voxel,
                            const IcpOptions& options);

// The point-to-plane rms and count of `source` under `pose` against `target`,
// correspondences within `distance`.
struct OverlapFit {
  double rms = 0;
  std::size_t count = 0;
};
OverlapFit overlapFit(const SurfaceSamples& source, const Eigen::Isometry3d& pose, const SampleGrid& target,
                      const SurfaceSamples& target_samples, double distance, double min_cos);

}  // namespace seamline::registration
