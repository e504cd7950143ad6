#pragma once
// One ICP case for the test against PCL's and for bench_icp, so both measure
// the same data: two views of a simulated part (registration/merge_scene.h),
// view 2's flange pose misplaced by 5 mm and 1 deg, both as the surface
// samples merge makes (voxel centroids of 3 x the point spacing).
#include <algorithm>
#include <string>
#include <vector>

#include "core/cloud_checks.h"
#include "registration/merge_scene.h"
#include "registration/surface_samples.h"

namespace seamline::testing {

struct IcpCase {
  std::string name;
  TwoSided views;
  std::vector<Eigen::Isometry3d> flange;  // view 2 misplaced
  registration::SurfaceSamples source, target;
  double voxel = 0;
  Eigen::Isometry3d belongs;  // view 2's camera where it belongs (with view 1, the reference)
};

// `scene` seen from azimuths a0 and a1; view 2 misplaced along `direction` and
// turned about `axis` through `pivot` (world frame).
inline IcpCase makeIcpCase(const std::string& scene, double a0, double a1, const Eigen::Vector3d& direction,
                           const Eigen::Vector3d& axis, const Eigen::Vector3d& pivot) {
  IcpCase c;
  c.name = scene;
  c.views = twoViews(scene, a0, a1, 6);
  const auto& t = c.views;
  const Eigen::Isometry3d& W = t.robot.base_from_world;
  const Eigen::Isometry3d X = t.robot.hand_eye;
  c.flange = t.noisy_flange;
  c.flange[1] = misplacement(W * pivot, 5.0, 1.0, W.linear() * axis, W.linear() * direction) * c.flange[1];
  c.voxel = std::max(0.002, 3 * measureExtent(t.clouds[0]).spacing);  // as merge chooses it
  for (int k : {0, 1}) {
    const Eigen::Isometry3d pose = c.flange[k] * X;
    (k == 0 ? c.target : c.source) =
        registration::sampleSurface(t.clouds[k], 0, t.clouds[k].size(), pose, c.voxel, pose.translation());
  }
  c.belongs = (t.noisy_flange[0] * X) * (t.true_flange[0] * X).inverse() * t.true_flange[1] * X;
  return c;
}

// The largest distance, m, between where `correction` puts view 2's points on
// the part (within 0.25 m of it) and where they belong.
inline double partError(const IcpCase& c, const Eigen::Isometry3d& correction) {
  const Eigen::Isometry3d placed = correction * c.flange[1] * c.views.robot.hand_eye;
  const Eigen::Vector3d part = c.views.robot.base_from_world * Eigen::Vector3d(0, 0, 0.03);
  double worst = 0;
  for (const auto& p : c.views.clouds[1].points) {
    if (!isFinite(p)) continue;
    const Eigen::Vector3d q = c.belongs * p.cast<double>();
    if ((q - part).norm() < 0.25) worst = std::max(worst, (placed * p.cast<double>() - q).norm());
  }
  return worst;
}

}  // namespace seamline::testing
