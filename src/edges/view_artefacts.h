#pragma once
// Planes the sensor makes, not the part (docs/edge-pipeline.md, "Planes the
// sensor makes"): a fan of flying pixels or one scan line through the sensor,
// and a strip seen edge-on that a correlation window smears across a depth edge.
#include <vector>

#include "edges/edge_types.h"

namespace seamline::edges {

class VoxelGrid;

struct ViewArtefactParams {
  double threshold = 0.005;  // m: planes.distance_threshold
  double spacing = 0.0015;   // m: the cloud's sample spacing (CloudScale::spacing)
  double voxel = 0.005;      // m: planes.voxel_size
};

// The sensor of the capture that holds most of the plane's voxels (the only
// one without captures split in the grid).
const Eigen::Vector3d& dominantSensor(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors);

// Removes from `raw` the planes through their sensor and the edge-on strips;
// needs a sensor per capture (or one), not a world frame without a viewpoint.
void dropSensorArtefactPlanes(std::vector<Plane>& raw, const VoxelGrid& grid, const ViewSensors& sensors,
                              const ViewArtefactParams& params);

// An edge-on strip: most voxels seen at more than 82 deg from the plane's
// normal, and narrower across, seen from the sensor, than 32 samples and two
// voxels. Exposed for the tests.
bool isEdgeOnStrip(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, const ViewArtefactParams& params);

// A plane its sensors see through (to points more than 3 thresholds behind it)
// over more cells of its box than it fills, when it fills less than half and
// most of its voxels lie in separate pieces more than 20 deg off it: not one
// surface. Run on merged planes (slices of one noisy surface are merged).
bool isSeenThrough(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, const ViewArtefactParams& params);
void dropSeenThroughPlanes(std::vector<Plane>& planes, const VoxelGrid& grid, const ViewSensors& sensors,
                           const ViewArtefactParams& params);

}  // namespace seamline::edges
