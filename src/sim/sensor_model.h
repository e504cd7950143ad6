#pragma once
// Depth noise of the sensors in the method notes.
#include "core/config.h"

namespace seamline::sim {

struct SensorModel {
  SensorKind kind = SensorKind::Kinect;
  double nominal_focal_px = 525.0;  // at 640 px width
  double depth_unit = 0.0;          // m; depth quantisation step (0 = none)
  bool noisy = true;
  // A line scanner's profiles: one image row of `row_stride` (same field of
  // view, rows that much farther apart than the columns).
  int row_stride = 1;

  // Standard deviation of the depth (along the ray) at depth z, metres.
  double depthSigma(double z) const;
};

// kinect: sigma_z = 1.2 mm + 1.9 mm/m^2 (z - 0.4 m)^2 (Nguyen et al. 2012), 525 px.
// d435: sigma_z = z^2 * 0.08 px / (430 px * 0.05 m), 0.5 mm depth units, 462 px.
// ideal: no noise.
// line_scanner: a laser profiler swept over the part (the real scans' LiDAR on a
// robot): 525 px along a line, lines 3 px apart, sigma 1.5 mm along the ray.
SensorModel makeSensorModel(SensorKind kind);

}  // namespace seamline::sim
