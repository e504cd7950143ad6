#pragma once
// The edge-seam pipeline of method A, as stages that can also run one by one,
// so the workbench can re-run from the stage whose parameters changed.
#include "core/config.h"
#include "core/progress.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

using EdgeStage = seamline::EdgeStage;

// The free-space side of every plane is the side of this point.
Eigen::Vector3d viewpointFor(const PointCloud& cloud, const ViewpointParams& params);

// The sensor of every point: each cloud's own VIEWPOINT (PointCloud::views),
// or the one position of the config.
std::vector<PointCloud::View> viewpointsFor(const PointCloud& cloud, const ViewpointParams& params);

// True when no viewpoint is usable and the free-space sides must come from the
// data: from_file false with position [0, 0, 0], or every VIEWPOINT is the
// origin and the origin lies inside the cloud's central box, on a big plane or
// on the far side of the biggest plane from the other planes (a world frame).
bool sidesFromData(const std::vector<PointCloud::View>& views, const ViewpointParams& params, const CloudScale& scale,
                   const VoxelGrid& grid, const std::vector<Plane>& planes, double on_plane_distance);

// Runs every stage. Throws Error (no valid points, nothing left after the
// pass-through, no plane found) or CancelledError. Line uids are 0, 1, ...
EdgeResult runEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, Progress* progress = nullptr);

// Re-runs `from` and every later stage on a complete result of the same cloud
// (an incomplete one is run from the start); equal to a full run with `config`
// when `from` is at most firstAffectedStage(old config, config). Strong
// guarantee: on an exception (error, cancel) `result` is unchanged. Lines that
// are the same seam as before keep their uid.
void rerunEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, EdgeStage from, EdgeResult& result,
                       Progress* progress = nullptr);

// The stage a re-run of `result` from `from` starts at: the pass-through for an
// incomplete result or one whose re-run data is dropped, the planes stage when
// only the grid is gone, else `from`. The corners stage needs none of the
// re-run data: from it (or None) a complete result starts where asked.
EdgeStage rerunStart(const EdgeResult& result, EdgeStage from);

// The heap memory of the re-run data `result` holds (shared with its copies).
std::size_t rerunDataBytes(const EdgeResult& result);

// Frees the re-run data of `result` and of every copy sharing it (a result
// stays complete: lines and uids are still carried over by its re-runs, which
// start from the pass-through). Not while a re-run of one of them runs: the
// caller serialises (the workbench runs one job at a time and drops between).
void dropRerunData(const EdgeResult& result);

}  // namespace seamline::edges
