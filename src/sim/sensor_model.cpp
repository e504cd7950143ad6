#include "sim/sensor_model.h"

#include "core/errors.h"

namespace seamline::sim {

double SensorModel::depthSigma(double z) const {
  if (!noisy) return 0.0;
  if (name == "kinect") return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
  if (name == "d435") return z * z * 0.08 / (430.0 * 0.050);
  return 0.0;
}

SensorModel makeSensorModel(const std::string& name) {
  SensorModel m;
  m.name = name;
  if (name == "kinect") {
    m.nominal_focal_px = 525.0;
  } else if (name == "d435") {
    m.nominal_focal_px = 462.0;
    m.depth_unit = 0.0005;
  } else if (name == "ideal") {
    m.nominal_focal_px = 525.0;
    m.noisy = false;
  } else {
    throw Error("unknown sensor model '" + name + "'; use kinect, d435 or ideal");
  }
  return m;
}

}  // namespace seamline::sim
