#pragma once
// The Kinect v1 (the published method's sensor) through libfreenect, which
// Debian's OpenNI2 has no driver for. Depth registered to colour: by the
// library (FREENECT_DEPTH_REGISTERED) where it offers it, otherwise from the
// raw 11-bit disparity, converted to millimetres and aligned to the colour
// camera by the shared frame processing with the Kinect v1's nominal
// calibration. The same code runs on libfreenect's fakenect player (a drop-in
// library that replays a dump folder named by FAKENECT_PATH), which offers only
// the raw path; that is how it is tested without hardware.
#include <memory>

#include "capture/capture_source.h"

namespace seamline::capture {

// The Kinect v1's nominal cameras (640 x 480): the IR (depth) camera, the RGB
// camera, and the depth-to-colour transform (2.5 cm along x).
Intrinsics kinectV1DepthIntrinsics();
Intrinsics kinectV1ColorIntrinsics();
Eigen::Isometry3d kinectV1DepthToColor();
// The raw 11-bit disparity of the Kinect v1 and depth in metres (0 = no return,
// the sensor's 2047 and values beyond its range).
double kinectV1RawToMetres(std::uint16_t raw);
std::uint16_t kinectV1MetresToRaw(double metres);

// True when the libfreenect loaded into the process is fakenect.
bool freenectIsFakenect();

class FreenectSource : public CaptureSource {
 public:
  FreenectSource();
  ~FreenectSource() override;
  std::string backend() const override { return "freenect"; }
  std::vector<DeviceInfo> listDevices() override;
  void open(const std::string& uri) override;  // "" or "0" = the first Kinect, "1" the second, ...
  std::vector<VideoMode> videoModes() const override;
  void start() override;
  GrabResult grab(RgbdFrame& frame) override;
  void stop() override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace seamline::capture
