#pragma once
// Recorded RGB-D frames in a folder, TUM RGB-D style (docs/capture.md):
//   intrinsics.yaml     depth and colour intrinsics, depth_scale, depth_to_color
//   associations.txt    "timestamp rgb/000000.png depth/000000.png" per frame
//   rgb/NNNNNN.png      8-bit RGB
//   depth/NNNNNN.png    16-bit, in units of depth_scale (0 = no return)
#include <string>

#include "capture/capture_source.h"

namespace seamline::capture {

// Writes frames into a folder (created if missing). The first frame fixes the
// intrinsics; each frame's images are written atomically.
class Recorder {
 public:
  explicit Recorder(std::string folder);
  void write(const RgbdFrame& frame);
  std::size_t frames() const { return count_; }

 private:
  std::string folder_;
  std::size_t count_ = 0;
  std::string associations_;
};

class PlaybackSource : public CaptureSource {
 public:
  explicit PlaybackSource(std::string folder) : folder_(std::move(folder)) {}
  std::string backend() const override { return "playback"; }
  std::vector<DeviceInfo> listDevices() override;
  void open(const std::string& uri) override;  // uri: the folder (or empty: the one given at construction)
  // One mode: the frames' size at the recorded rate (the median step between the
  // timestamps, rounded; 30 fps when fewer than two frames or no step is positive).
  std::vector<VideoMode> videoModes() const override;
  void start() override { running_ = true; }
  GrabResult grab(RgbdFrame& frame) override;  // !ok and end at the end; !ok naming the frame when one is broken
  void stop() override { running_ = false; }
  bool replaysRecordedTime() const override { return true; }

 private:
  struct Entry {
    double timestamp = 0;
    std::string rgb, depth;
  };
  std::string folder_;
  RgbdFrame layout_;  // intrinsics, scale, extrinsics
  std::vector<Entry> entries_;
  std::size_t next_ = 0;
  bool running_ = false;
};

}  // namespace seamline::capture
