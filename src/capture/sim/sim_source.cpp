#include "capture/sim/sim_source.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/errors.h"
#include "sim/simulator.h"

namespace seamline::capture {

std::vector<DeviceInfo> SimSource::listDevices() {
  std::vector<DeviceInfo> out;
  for (const auto& s : sim::sceneNames())
    out.push_back({s, "simulated " + std::string(enumName(params_.sensor)) + " looking at a " + s});
  return out;
}

void SimSource::open(const std::string& uri) {
  const std::string scene = uri.empty() ? "tjoint" : uri;
  sim::makeScene(scene, params_.table);  // throws Error for an unknown scene
  Config c;
  c.sim = params_;
  validateConfig(c);
  // A real device's open blocks its caller this long; the workbench must not freeze meanwhile.
  if (params_.open_seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(params_.open_seconds));
  scene_ = scene;
  frame_ = 0;
}

std::vector<VideoMode> SimSource::videoModes() const {
  std::vector<VideoMode> out{{params_.width, params_.height, 30}};
  for (const VideoMode& m :
       {VideoMode{320, 240, 30}, VideoMode{640, 480, 30}, VideoMode{848, 480, 30}, VideoMode{1280, 720, 30}})
    if (!(m == out.front())) out.push_back(m);
  return out;
}

void SimSource::setVideoMode(const VideoMode& mode) {
  const std::vector<VideoMode> modes = videoModes();
  if (std::find(modes.begin(), modes.end(), mode) == modes.end()) CaptureSource::setVideoMode(mode);  // throws
  // The same horizontal field of view at the new width: a configured focal length
  // scales with it (0, the sensor's own, does so by itself).
  if (params_.focal_px > 0) params_.focal_px *= double(mode.width) / params_.width;
  params_.width = mode.width;
  params_.height = mode.height;
}

GrabResult SimSource::grab(RgbdFrame& f) {
  if (scene_.empty()) return {false, "the simulated sensor is not open"};
  if (!running_) return {false, "the simulated sensor is not started"};
  SimParams p = params_;
  p.seed = params_.seed + frame_;
  const sim::SimOutput out = sim::simulate(scene_, p);
  Intrinsics k{out.camera.width, out.camera.height, out.camera.fx, out.camera.fy, out.camera.cx, out.camera.cy};
  f.depth_intrinsics = f.color_intrinsics = k;
  f.depth_to_color = Eigen::Isometry3d::Identity();
  // The sensor's own depth units: 1 mm as OpenNI2 gives, 0.5 mm as the thesis set its D435.
  f.depth_scale = p.sensor == SensorKind::D435 ? 0.0005 : (p.sensor == SensorKind::Ideal ? 0.0001 : 0.001);
  f.depth.assign(out.cloud.size(), 0);
  f.color = out.cloud.colors;
  for (std::size_t i = 0; i < out.cloud.size(); ++i) {
    const float z = out.cloud.points[i].z();
    if (std::isfinite(z) && z > 0)
      f.depth[i] = static_cast<std::uint16_t>(std::min(65535.0, std::round(z / f.depth_scale)));
  }
  f.timestamp_us = frame_ * 33333;
  ++frame_;
  return {};
}

}  // namespace seamline::capture
