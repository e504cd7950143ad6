#pragma once
// One RGB-D frame as a sensor SDK delivers it, before any processing.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "core/types.h"

namespace seamline::capture {

struct Intrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // px (pinhole, no distortion)
};

struct RgbdFrame {
  Intrinsics depth_intrinsics;
  Intrinsics color_intrinsics;
  // Maps a point from the depth camera's frame to the colour camera's frame.
  Eigen::Isometry3d depth_to_color = Eigen::Isometry3d::Identity();
  double depth_scale = 0.001;        // m per depth unit (1 mm for OpenNI2, 0.5 mm as the thesis set a D435)
  std::vector<std::uint16_t> depth;  // row-major, 0 = no return
  std::vector<Rgb> color;            // row-major, empty when there is no colour stream
  std::uint64_t timestamp_us = 0;
};

}  // namespace seamline::capture
