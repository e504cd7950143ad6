#pragma once
// RealSense D400 through librealsense2; built only when CMake finds the SDK.
// It delivers raw depth and colour with their intrinsics and extrinsics: the
// alignment and deprojection are the shared, tested code of frame_processing.h.
#include <memory>

#include "capture/capture_source.h"

namespace seamline::capture {

class RealSenseSource : public CaptureSource {
 public:
  RealSenseSource();
  ~RealSenseSource() override;
  std::string backend() const override { return "realsense"; }
  std::vector<DeviceInfo> listDevices() override;
  void open(const std::string& uri) override;  // a serial number, or "" for the first camera
  std::vector<VideoMode> videoModes() const override;
  void start() override;
  GrabResult grab(RgbdFrame& frame) override;
  void stop() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seamline::capture
