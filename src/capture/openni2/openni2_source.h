#pragma once
#include <memory>

#include "capture/capture_source.h"

namespace seamline::capture {

// Kinect / Xtion (and the runtime's "Dummy" device, and .oni recordings) through the OpenNI2 API.
// The OpenNI2 runtime is initialised once per process and never shut down:
// Debian's OpenNI2 2.2 crashes in OpenNI::shutdown() because a driver thread
// (seen with the Dummy driver) outlives its streams; the OS cleans up at exit.
class OpenNI2Source : public CaptureSource {
 public:
  OpenNI2Source();
  ~OpenNI2Source() override;
  std::string backend() const override { return "openni2"; }
  std::vector<DeviceInfo> listDevices() override;
  // "" = the first device; "Dummy" = OpenNI2's test device; a path ending in .oni
  // = a recording (OpenNI2's OniFile driver), played once from its start, frame
  // by frame (every recorded frame, none skipped). A recording whose depth
  // stream Debian's player cannot deliver (recorded without the cropping
  // property, as the Dummy device's are) is refused here, naming the cause.
  void open(const std::string& uri) override;
  std::vector<VideoMode> videoModes() const override;
  // Before the first start only: the driver's streams start once per source (see stop()).
  void setVideoMode(const VideoMode& mode) override;
  void start() override;
  GrabResult grab(RgbdFrame& frame) override;
  void stop() override;

 private:
  GrabResult endOfRecording();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What listDevices() keeps of OpenNI2's enumeration, in its order: the connected
// sensors. The Dummy test device and .oni recordings open by name but are not
// sensors that are there; OpenNI2 enumerates them too once they were opened.
std::vector<DeviceInfo> connectedOpenNI2Devices(const std::vector<DeviceInfo>& enumerated);

}  // namespace seamline::capture
