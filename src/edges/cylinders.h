#pragma once
// Pipes and round bars beside the planes, and the curved seams where they meet
// a plane (a circle, or an ellipse when the pipe stands at an angle).
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/progress.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// RANSAC on voxel centroids and their local normals (two oriented points give
// an axis and a radius), on the voxels no plane took; planes that are strips of
// a found cylinder (a plane hypothesis tangent to a pipe) are given to it and
// removed from `planes`. With a `viewpoint`, a cylinder must be seen from
// outside (a concave edge's rounded voxels fit a small one seen from inside).
// Radii under two voxels are not searched (a plate's rim would fit them).
// The full-resolution inliers (points of the cylinder's voxels and the
// neighbouring ones within the threshold of the surface) refine each cylinder;
// one whose refit leaves the radius limits is dropped.
std::vector<FoundCylinder> findCylinders(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                                         std::vector<Plane>& planes, const CylinderParams& params, double threshold,
                                         const Eigen::Vector3d* viewpoint, Progress* progress = nullptr);

// Every plane that a cylinder crosses at more than 30 deg from its axis gives
// the intersection curve, sampled every `step`, kept where the plane's voxels
// outside the cylinder and the cylinder's voxels both lie within `near` of it;
// runs split at gaps over `max_gap` and shorter than `min_length` are dropped.
std::vector<EdgeCurve> findCurves(const VoxelGrid& grid, const std::vector<Plane>& planes,
                                  const std::vector<FoundCylinder>& cylinders, double step, double near, double max_gap,
                                  double min_length, double threshold);

}  // namespace seamline::edges
