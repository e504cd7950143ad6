#pragma once
// Camera placements for the view presets (plain math, testable without VTK).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/types.h"

namespace seamline::app {

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d focal_point = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d view_up = -Eigen::Vector3d::UnitY();
};

enum class ViewPreset {
  Sensor,  // along the sensor's line of sight, all of the part in view (the reset view)
  Top,     // down the scene's up direction
  Front,   // level, from the sensor's side
  Side,    // level, a quarter turn around the part from the front
};

// `up` is the scene's up (the table's free-space normal when a plane is known,
// else the camera's -y); `view_angle_deg` the camera's vertical view angle and
// `aspect` the view's width / height: the bounds fit in both directions.
CameraPose presetPose(ViewPreset preset, const Eigen::AlignedBox3d& bounds, const Eigen::Vector3d& sensor_origin,
                      const Eigen::Vector3d& up, double view_angle_deg, double aspect = 1.0);

// Looking along a line from beyond its first end, the whole line in view.
// The cloud's extent for framing it: the 0.5 and 99.5 percentiles of a sample of
// its points on each axis, so that a few flying pixels do not make the part a
// speck in the reset view; empty without finite points.
Eigen::AlignedBox3d robustBounds(const PointCloud& cloud);

CameraPose lookAlongLine(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& up,
                         double view_angle_deg);

}  // namespace seamline::app
