#include "sim/multi_view.h"

#include <Eigen/Geometry>

namespace seamline::sim {

PointCloud cloudInWorld(const PointCloud& cloud, const Camera& cam) {
  PointCloud w = cloud;
  const Eigen::Matrix3f R = cam.world_from_camera.cast<float>();
  const Eigen::Vector3f eye = cam.eye.cast<float>();
  for (auto& p : w.points)
    if (isFinite(p)) p = eye + R * p;
  w.sensor_origin = eye;
  w.sensor_orientation = Eigen::Quaternionf(R).normalized();
  w.views.clear();
  return w;
}

MultiViewOutput simulateViews(const std::string& scene_name, const SimParams& params) {
  const Scene scene = makeScene(scene_name, params);
  MultiViewOutput out;
  const int n = std::max(1, params.views);
  const double step = params.view_step_deg > 0 ? params.view_step_deg : 360.0 / n;
  for (int k = 0; k < n; ++k) {
    SimParams pk = params;
    pk.azimuth_deg = params.azimuth_deg + k * step;
    pk.seed = params.seed + static_cast<std::uint64_t>(k);
    const Camera cam = makeCamera(pk, scene);
    out.clouds.push_back(cloudInWorld(renderCloud(scene, cam, pk), cam));
    out.cameras.push_back(cam);
  }
  out.truth = truthFor(scene, out.cameras);
  out.truth.frame = "world";
  return out;
}

}  // namespace seamline::sim
