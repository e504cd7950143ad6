#include "app/view/view_presets.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace seamline::app {

namespace {

// Distance at which a sphere of `radius` fills the view angle.
double fitDistance(double radius, double view_angle_deg) {
  const double half = 0.5 * view_angle_deg * M_PI / 180.0;
  return std::max(radius, 1e-3) / std::sin(std::max(half, 1e-3));
}

// `v` without its component along unit `n`, normalized; `fallback` when that vanishes.
Eigen::Vector3d inPlane(const Eigen::Vector3d& v, const Eigen::Vector3d& n, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d p = v - v.dot(n) * n;
  return p.norm() > 1e-9 ? Eigen::Vector3d(p.normalized()) : fallback;
}

}  // namespace

CameraPose presetPose(ViewPreset preset, const Eigen::AlignedBox3d& bounds, const Eigen::Vector3d& sensor_origin,
                      const Eigen::Vector3d& up_in, double view_angle_deg, double aspect) {
  // The narrower of the two view angles decides what fits.
  const double half = 0.5 * view_angle_deg * M_PI / 180.0;
  const double horizontal = 2 * std::atan(std::tan(half) * std::max(aspect, 1e-3)) * 180.0 / M_PI;
  view_angle_deg = std::min(view_angle_deg, horizontal);
  const Eigen::Vector3d up =
      up_in.norm() > 1e-9 ? Eigen::Vector3d(up_in.normalized()) : Eigen::Vector3d(-Eigen::Vector3d::UnitY());
  const Eigen::Vector3d centre = bounds.isEmpty() ? Eigen::Vector3d(0, 0, 1) : bounds.center();
  const double radius = bounds.isEmpty() ? 0.5 : 0.5 * bounds.diagonal().norm();
  const double distance = fitDistance(radius, view_angle_deg);
  // The sensor's line of sight, level: "front" faces the part from the sensor's side.
  Eigen::Vector3d sight = centre - sensor_origin;
  if (sight.norm() < 1e-9) sight = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d anyLevel = inPlane(Eigen::Vector3d::UnitZ(), up, up.unitOrthogonal());
  const Eigen::Vector3d level = inPlane(sight, up, anyLevel);
  CameraPose pose;
  pose.focal_point = centre;
  switch (preset) {
    case ViewPreset::Sensor: {
      // On the sensor's line of sight to the part, far enough back to see all of
      // it (a view narrower than the sensor's starts behind the sensor).
      const double range = (centre - sensor_origin).norm();
      const Eigen::Vector3d dir = range > 1e-6 ? Eigen::Vector3d((centre - sensor_origin) / range) : level;
      pose.position = centre - distance * dir;
      pose.view_up = inPlane(up, (centre - pose.position).normalized(), -Eigen::Vector3d::UnitY());
      break;
    }
    case ViewPreset::Top:
      pose.position = centre + distance * up;
      pose.view_up = level;  // the far side of the part at the top of the view
      break;
    case ViewPreset::Front:
      pose.position = centre - distance * level;
      pose.view_up = up;
      break;
    case ViewPreset::Side:
      pose.position = centre - distance * up.cross(level).normalized();
      pose.view_up = up;
      break;
  }
  return pose;
}

CameraPose lookAlongLine(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& up,
                         double view_angle_deg) {
  Eigen::Vector3d dir = p1 - p0;
  const double length = dir.norm();
  dir = length > 1e-9 ? Eigen::Vector3d(dir / length) : Eigen::Vector3d::UnitZ();
  CameraPose pose;
  pose.focal_point = 0.5 * (p0 + p1);
  // Far enough back that the near end does not fill the view, slightly above the line.
  const double back = std::max(0.15, 0.5 * length + fitDistance(0.05, view_angle_deg));
  const Eigen::Vector3d lift = inPlane(up, dir, dir.unitOrthogonal());
  pose.position = pose.focal_point - back * dir + 0.15 * back * lift;
  pose.view_up = lift;
  return pose;
}

Eigen::AlignedBox3d robustBounds(const PointCloud& cloud) {
  Eigen::AlignedBox3d box;
  std::vector<float> xs, ys, zs;
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 50000);
  for (std::size_t i = 0; i < cloud.size(); i += step)
    if (isFinite(cloud.points[i])) {
      xs.push_back(cloud.points[i].x());
      ys.push_back(cloud.points[i].y());
      zs.push_back(cloud.points[i].z());
    }
  if (xs.empty()) return box;
  auto pct = [](std::vector<float>& v, double q) {
    const std::size_t k = static_cast<std::size_t>(q * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return double(v[k]);
  };
  box.extend(Eigen::Vector3d(pct(xs, 0.005), pct(ys, 0.005), pct(zs, 0.005)));
  box.extend(Eigen::Vector3d(pct(xs, 0.995), pct(ys, 0.995), pct(zs, 0.995)));
  return box;
}

}  // namespace seamline::app
