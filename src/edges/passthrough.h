#pragma once
#include <cstdint>
#include <vector>

#include "core/config.h"
#include "core/progress.h"
#include "core/types.h"
#include "edges/compact_indices.h"

namespace seamline::edges {

// Step 2: indices of the finite points inside the x, y, z limits and within
// max_range of `viewpoint`. Throws Error when nothing is left, saying why;
// CancelledError when `progress` (may be null) is cancelled.
CompactIndices passThrough(const PointCloud& cloud, const PassThroughParams& params, const Eigen::Vector3d& viewpoint,
                           const Progress* progress = nullptr);

}  // namespace seamline::edges
