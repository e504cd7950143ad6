#pragma once
// The scale of a cloud, measured once from its points: how far apart the
// samples are (and, for line scanners, the scan lines) and how thick the noise
// is. The parameters that depend on them default to values derived from these
// (config value 0); docs/edge-pipeline.md gives the rules.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "edges/compact_indices.h"

namespace seamline::edges {

struct CloudScale {
  // Median distance from a point to its nearest neighbour, m.
  double spacing = 0;
  // Median distance to the nearest neighbour that lies across the direction of
  // the nearest one (at least 60 deg from it), m: the scan-line spacing of a
  // line scanner; about `spacing` (up to 1.4x) for an area sensor.
  double line_spacing = 0;
  // Median rms of local plane fits over a few spacings, m: the sensor's noise
  // where the surface is flat (edges are outvoted).
  double noise = 0;
  bool line_scanner = false;  // line_spacing > 2 spacing
  int samples = 0;            // points measured
  // The box of the central 98 % of the sampled points, per axis.
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
};

// Measures `kept` (indices of finite points of `cloud`) on a seeded sample of
// at most 2000 points: image neighbours for organized clouds, a hash grid
// around the sample otherwise. Deterministic; a few milliseconds.
CloudScale estimateScale(const PointCloud& cloud, const CompactIndices& kept, std::uint64_t seed);

// The values the pipeline uses: the config's where it sets them (non-zero),
// else derived from the scale (docs/edge-pipeline.md, "Scale from the data").
// min_length is the config's: the shortest seam is a property of the parts.
struct DerivedParams {
  double voxel_size = 0.005;
  double near_distance = 0.015;
  int min_points = 8;
  double max_gap = 0.015;
  double min_length = 0.02;
};
DerivedParams deriveParams(const EdgeConfig& config, const CloudScale& scale);

// The config with the derived values filled in (every 0 = automatic replaced).
EdgeConfig resolvedConfig(const EdgeConfig& config, const CloudScale& scale);

}  // namespace seamline::edges
