#pragma once
// The edge-seam pipeline of method A, as stages that can also run one by one,
// so the workbench can re-run from the stage whose parameters changed.
#include "core/config.h"
#include "core/progress.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

enum class EdgeStage { PassThrough, Planes, Merge, Points, Lines, Corners };

// The free-space side of every plane is the side of this point.
Eigen::Vector3d viewpointFor(const PointCloud& cloud, const ViewpointParams& params);

// Runs every stage. Throws Error (no valid points, nothing left after the
// pass-through, no plane found) or CancelledError.
EdgeResult runEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, Progress* progress = nullptr);

// Re-runs `from` and every later stage on a result of the same cloud.
void rerunEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, EdgeStage from, EdgeResult& result,
                       Progress* progress = nullptr);

}  // namespace seamline::edges
