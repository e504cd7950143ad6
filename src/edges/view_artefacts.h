#pragma once
// Planes the sensor makes, not the part (docs/edge-pipeline.md, stages 5 and
// 6b): a fan of flying pixels or one scan line through the sensor, a strip seen
// edge-on that a correlation window smears across a depth edge, and a plane
// laid across narrow strips that the sensor sees through.
#include <vector>

#include "edges/edge_types.h"

namespace seamline::edges {

class VoxelGrid;

struct ViewArtefactParams {
  double threshold = 0.005;  // m: planes.distance_threshold
  double pitch = 0.0017;     // rad between samples (the Kinect's 1/580): samplePitch
};

// The angle between neighbouring samples as the sensors see them: the cloud's
// sample spacing (CloudScale::spacing, m) over the median range of its voxels.
double samplePitch(const VoxelGrid& grid, const ViewSensors& sensors, double spacing);

// Removes from `raw` the planes through their sensor and the edge-on strips;
// needs a sensor per capture (or one), not a world frame without a viewpoint.
void dropSensorArtefactPlanes(std::vector<Plane>& raw, const VoxelGrid& grid, const ViewSensors& sensors,
                              const ViewArtefactParams& params);

// An edge-on strip, from every capture that holds a quarter of its voxels:
// most of them seen at more than 82 deg from the plane's normal, and narrower
// across, as that sensor sees it, than 32 samples and two voxels. Exposed for
// the tests.
bool isEdgeOnStrip(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, const ViewArtefactParams& params);

// A plane its sensors see through (to points more than 3 thresholds behind it)
// over more cells of its box than it fills, when it fills less than half and
// most of its voxels lie in separate pieces more than 20 deg off it: not one
// surface. Run on merged planes (slices of one noisy surface are merged).
bool isSeenThrough(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, const ViewArtefactParams& params);
void dropSeenThroughPlanes(std::vector<Plane>& planes, const VoxelGrid& grid, const ViewSensors& sensors,
                           const ViewArtefactParams& params);

}  // namespace seamline::edges
