#pragma once
// A plane RANSAC laid across a step: the tops of two stacked plates (a lap, 8 mm
// apart) held within the threshold by a plane tilted a few degrees, its rms
// twice the sensor's. Along the surfaces' own normal (fitted to the larger side
// of a first split along the mean clear neighbourhood normal, which the step's
// edge tilts by about a degree) its voxels' heights
// fall in two groups much further apart than their spread; one flat surface,
// warped or not, gives one group (a bend spreads heights evenly: never two),
// and each group of a step is one piece.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "edges/voxel_grid.h"

namespace seamline::edges {

struct StepSplitParams {
  double threshold = 0.005;      // m: planes.distance_threshold; the step is at least this high
  double spread_ratio = 4;       // the groups' means further apart than this many of their rms
  std::size_t min_voxels = 80;   // each group holds at least this many (planes.min_area)
  double min_piece_share = 0.8;  // and that share of it in one connected piece
};

// The voxels of the smaller height group when `voxels` hold a step (empty when
// they do not). `normal` is the plane's, the fallback where too few voxels have
// a clear neighbourhood normal.
std::vector<std::uint32_t> voxelsAcrossAStep(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels,
                                             const Eigen::Vector3d& normal, const StepSplitParams& params);

}  // namespace seamline::edges
