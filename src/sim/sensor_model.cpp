#include "sim/sensor_model.h"

namespace seamline::sim {

double SensorModel::depthSigma(double z) const {
  if (!noisy) return 0.0;
  switch (kind) {
    case SensorKind::Kinect: return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
    case SensorKind::D435: return z * z * 0.08 / (430.0 * 0.050);
    case SensorKind::Ideal: return 0.0;
    case SensorKind::LineScanner: return 0.0015;
  }
  return 0.0;
}

SensorModel makeSensorModel(SensorKind kind) {
  SensorModel m;
  m.kind = kind;
  switch (kind) {
    case SensorKind::Kinect: m.nominal_focal_px = 525.0; break;
    case SensorKind::D435:
      m.nominal_focal_px = 462.0;
      m.depth_unit = 0.0005;
      break;
    case SensorKind::Ideal:
      m.nominal_focal_px = 525.0;
      m.noisy = false;
      break;
    case SensorKind::LineScanner:
      m.nominal_focal_px = 525.0;
      m.row_stride = 3;
      break;
  }
  return m;
}

}  // namespace seamline::sim
