#pragma once
// One part captured from several sensor poses (sim.views, 2-4), as a robot
// moving a camera around it or several fixed cameras give it: each cloud in the
// world frame (z up, the table at z = 0) with its camera's pose as its
// VIEWPOINT, and one truth of what any of the cameras sees.
#include <string>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "sim/simulator.h"

namespace seamline::sim {

struct MultiViewOutput {
  std::vector<PointCloud> clouds;  // world frame, organized; sensor_origin / orientation: the camera's pose
  std::vector<Camera> cameras;
  Truth truth;  // world frame
};

// View k looks from azimuth_deg + k * step (step = view_step_deg, or 360 / views
// when that is 0) with noise seed seed + k; everything else as `params`.
MultiViewOutput simulateViews(const std::string& scene_name, const SimParams& params);

// The cloud of `camera` (in its frame) moved into the world frame.
PointCloud cloudInWorld(const PointCloud& cloud, const Camera& camera);

}  // namespace seamline::sim
