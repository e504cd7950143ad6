#pragma once
#include "capture/capture_source.h"

namespace seamline::capture {

// The simulator as a sensor: device URIs are scene names (sim::sceneNames());
// every grab renders the scene with new noise (seed + frame number),
// so a run repeats exactly and a temporal median has something to average.
class SimSource : public CaptureSource {
 public:
  explicit SimSource(SimParams params) : params_(std::move(params)) {}
  std::string backend() const override { return "sim"; }
  std::vector<DeviceInfo> listDevices() override;
  void open(const std::string& uri) override;
  // The configured size and the usual sensor sizes (320x240 to 1280x720), 30 fps.
  std::vector<VideoMode> videoModes() const override;
  void setVideoMode(const VideoMode& mode) override;
  void start() override { running_ = true; }
  GrabResult grab(RgbdFrame& frame) override;
  void stop() override { running_ = false; }

 private:
  SimParams params_;
  std::string scene_;
  bool running_ = false;
  std::uint64_t frame_ = 0;
};

}  // namespace seamline::capture
