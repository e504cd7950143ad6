#pragma once
// Orders the marked points along the seam, for paths that turn back on
// themselves (U, S): sorting by one coordinate, as the thesis did, fails there.
#include <Eigen/Core>

#include <vector>

#include "core/config.h"
#include "core/types.h"

namespace seamline::seam {

struct OrderedPoints {
  std::vector<Eigen::Vector3d> backbone;  // voxel centroids along the longest shortest path
  std::vector<Eigen::Vector3d> points;    // the marked points, sorted by arc length
  std::vector<double> arc;                // each point's arc length along the backbone, m
  double length = 0;                      // the backbone's length, m
  bool closed = false;                    // a loop: the backbone ends where it starts
};

// Voxel centroids of the points form a graph (edges up to link_distance); the
// longest shortest path (two Dijkstra sweeps) is the seam's backbone; for a closed
// loop the way back through the other half closes it; every point is projected
// onto it. Throws Error when fewer than 3 nodes remain.
OrderedPoints orderAlongPath(const PointCloud& cloud, const std::vector<std::uint32_t>& indices,
                             const SeamParams& params);

}  // namespace seamline::seam
