#pragma once
// The interface every capture backend implements (OpenNI2, RealSense, the
// simulated sensor, recorded playback). Device loss is a value, not a crash.
#include <memory>
#include <string>
#include <vector>

#include "capture/rgbd_frame.h"
#include "core/config.h"

namespace seamline::capture {

struct DeviceInfo {
  std::string uri;   // what --device takes
  std::string name;  // for people
};

struct VideoMode {
  int width = 0, height = 0, fps = 0;
  bool operator==(const VideoMode& o) const { return width == o.width && height == o.height && fps == o.fps; }
};

// "640x480 at 30 fps", for lists and messages.
std::string formatVideoMode(const VideoMode& mode);

struct GrabResult {
  bool ok = true;
  std::string error;  // why not, when !ok (e.g. "device unplugged")
  // The source has no more frames (the end of a recording): !ok, but no failure.
  // Every other !ok is an error, also in the middle of a recording.
  bool end = false;
};

class CaptureSource {
 public:
  virtual ~CaptureSource() = default;
  virtual std::string backend() const = 0;
  virtual std::vector<DeviceInfo> listDevices() = 0;
  // Throws Error with a message for the user.
  virtual void open(const std::string& uri) = 0;
  virtual std::vector<VideoMode> videoModes() const = 0;
  // The mode of the frames from the next start on: one of videoModes(). Throws
  // Error naming the modes there are when it is not one of them, or when the
  // backend cannot change it now. A backend with a single mode needs no
  // override: this one accepts that mode and refuses every other.
  virtual void setVideoMode(const VideoMode& mode);
  virtual void start() = 0;
  virtual GrabResult grab(RgbdFrame& frame) = 0;
  virtual void stop() = 0;
  // True when grab returns at once frames whose timestamps are the recorded
  // times (a recording): a live view plays them at that pace (FramePacer).
  virtual bool replaysRecordedTime() const { return false; }
};

struct CaptureOptions {
  std::string input;  // playback: the recording's folder
  SimParams sim;      // the simulated sensor's scene parameters
};

// "openni2", "freenect", "realsense", "sim", "playback". Throws Error for an unknown backend,
// or "realsense" in a build without librealsense2 (with how to get it).
std::unique_ptr<CaptureSource> makeCaptureSource(const std::string& backend, const CaptureOptions& options);
// The backends this build has, in the order --list prints them.
std::vector<std::string> availableBackends();

}  // namespace seamline::capture
