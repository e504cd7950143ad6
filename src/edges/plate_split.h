#pragma once
// Two plates side by side in one plane (a butt joint, docs/edge-pipeline.md):
// RANSAC sees one plane; the gap between them, a long straight channel without
// points across the plane's footprint, cuts it in two.
#include <vector>

#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

struct PlateSplitParams {
  double max_opening = 0.01;        // m: the widest gap looked for (lines.max_root_opening)
  double threshold = 0.005;         // m: planes.distance_threshold
  double min_area = 0.002;          // m^2: each plate at least planes.min_area
  double min_length = 0.02;         // m: the gap runs at least lines.min_length
  double cell = 0.0015;             // m: the raster of the footprint (the sampling, at least 1 mm)
  double line_spacing = 0.001;      // m: between the sensor's scan lines (the scale estimate's)
  std::size_t max_cells = 4000000;  // larger footprints (a whole cell's floor) are not searched
};

// Every plane whose inliers' footprint holds such a channel from one side of it
// to the other is replaced by its two sides, each refit on its own points (the
// points within the threshold of its plane); voxels go by their centroid.
// The background (a plane three times the area of every other, with another
// plane's centroid more than the threshold on its free side: parts on it; any
// dominant plane whose free side is a guess) is not searched.
// Returns the number of cuts.
int splitPlates(const PointCloud& cloud, const VoxelGrid& grid, std::vector<Plane>& planes,
                const PlateSplitParams& params);

}  // namespace seamline::edges
