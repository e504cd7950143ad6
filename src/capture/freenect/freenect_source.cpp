#include "capture/freenect/freenect_source.h"

#include <dlfcn.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <libfreenect.h>

#include "capture/frame_processing.h"
#include "core/errors.h"

namespace seamline::capture {

namespace {

// Disparity to depth of the Kinect v1 (the fit published with its first open
// drivers): z = 1 / (raw * -0.0030711016 + 3.3309495161), valid while the
// denominator is positive; 2047 is "no return".
constexpr double kRawA = -0.0030711016, kRawB = 3.3309495161;

bool fileExists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// fakenect ends the process (exit(1)) on a missing FAKENECT_PATH, index or
// frame file: check them first, so that a bad dump is an error message.
std::string checkFakenectDump() {
  const char* env = std::getenv("FAKENECT_PATH");
  if (!env || !*env)
    throw Error("the fakenect player is loaded (LD_LIBRARY_PATH) but FAKENECT_PATH does not name a dump folder");
  const std::string dir = env;
  const std::string index = dir + "/INDEX.txt";
  std::ifstream in(index);
  if (!in) throw Error("fakenect dump '" + dir + "' has no INDEX.txt");
  std::string line;
  int frames = 0, row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    if (line.size() < 3 || (line[0] != 'd' && line[0] != 'r' && line[0] != 'a') || line[1] != '-')
      throw Error("fakenect dump '" + dir + "', INDEX.txt line " + std::to_string(row) + ": '" + line +
                  "' is not TYPE-TIME-TIMESTAMP-NAME");
    if (!fileExists(dir + "/" + line))
      throw Error("fakenect dump '" + dir + "': '" + line + "' (INDEX.txt line " + std::to_string(row) +
                  ") is missing");
    frames += line[0] == 'd';
  }
  if (frames == 0) throw Error("fakenect dump '" + dir + "' has no depth frame");
  return dir;
}

}  // namespace

// Nominal values (the IR camera's 580 px and the RGB camera's 525 px at 640 x
// 480, 2.5 cm apart): a calibrated device should be registered by the library
// (FREENECT_DEPTH_REGISTERED uses the calibration stored in the Kinect).
Intrinsics kinectV1DepthIntrinsics() { return {640, 480, 580.0, 580.0, 319.5, 239.5}; }
Intrinsics kinectV1ColorIntrinsics() { return {640, 480, 525.0, 525.0, 319.5, 239.5}; }
Eigen::Isometry3d kinectV1DepthToColor() {
  // The RGB camera sits 2.5 cm to the IR camera's right (seen from behind the
  // sensor): a point's x is 2.5 cm smaller seen from it.
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(-0.025, 0, 0);
  return t;
}

double kinectV1RawToMetres(std::uint16_t raw) {
  if (raw == 0 || raw >= 2047) return 0;
  const double den = raw * kRawA + kRawB;
  if (den <= 0.1) return 0;  // beyond 10 m: outside the sensor's range
  return 1.0 / den;
}

std::uint16_t kinectV1MetresToRaw(double z) {
  if (!(z > 0)) return 2047;
  const double raw = std::round((1.0 / z - kRawB) / kRawA);
  return raw < 1 || raw > 2046 ? 2047 : static_cast<std::uint16_t>(raw);
}

bool freenectIsFakenect() {
  // fakenect exports its timing helpers; the real library does not.
  return dlsym(RTLD_DEFAULT, "sleep_highres") != nullptr;
}

struct FreenectSource::Impl {
  freenect_context* ctx = nullptr;
  freenect_device* dev = nullptr;
  bool started = false, registered = false;
  freenect_frame_mode depthMode{}, videoMode{};
  std::vector<std::uint16_t> depth;
  std::vector<std::uint8_t> video;
  bool newDepth = false, newVideo = false;
  std::uint32_t depthStamp = 0;
  std::chrono::steady_clock::time_point opened = std::chrono::steady_clock::now();

  void init() {
    if (ctx) return;
    if (freenectIsFakenect()) checkFakenectDump();
    if (freenect_init(&ctx, nullptr) < 0 || !ctx) {
      ctx = nullptr;
      throw Error("libfreenect did not start (is libusb usable? see docs/capture.md)");
    }
    freenect_set_log_level(ctx, FREENECT_LOG_ERROR);
    freenect_select_subdevices(ctx, FREENECT_DEVICE_CAMERA);
  }
};

namespace {

void onDepth(freenect_device* dev, void* data, std::uint32_t timestamp) {
  auto* impl = static_cast<FreenectSource::Impl*>(freenect_get_user(dev));
  if (!impl) return;
  const auto* px = static_cast<const std::uint16_t*>(data);
  impl->depth.assign(px, px + static_cast<std::size_t>(impl->depthMode.width) * impl->depthMode.height);
  impl->depthStamp = timestamp;
  impl->newDepth = true;
}

void onVideo(freenect_device* dev, void* data, std::uint32_t) {
  auto* impl = static_cast<FreenectSource::Impl*>(freenect_get_user(dev));
  if (!impl) return;
  const auto* px = static_cast<const std::uint8_t*>(data);
  impl->video.assign(px, px + static_cast<std::size_t>(impl->videoMode.width) * impl->videoMode.height * 3);
  impl->newVideo = true;
}

// The modes by enumeration: fakenect asserts on a format it does not have.
bool findDepthMode(freenect_depth_format format, freenect_frame_mode& out) {
  for (int i = 0; i < freenect_get_depth_mode_count(); ++i) {
    const freenect_frame_mode m = freenect_get_depth_mode(i);
    if (m.is_valid && m.depth_format == format && m.resolution == FREENECT_RESOLUTION_MEDIUM) {
      out = m;
      return true;
    }
  }
  return false;
}

}  // namespace

FreenectSource::FreenectSource() : impl_(std::make_unique<Impl>()) {}

FreenectSource::~FreenectSource() {
  if (impl_->dev) {
    if (impl_->started) {
      freenect_stop_depth(impl_->dev);
      freenect_stop_video(impl_->dev);
    }
    freenect_close_device(impl_->dev);
  }
  if (impl_->ctx) freenect_shutdown(impl_->ctx);
}

std::vector<DeviceInfo> FreenectSource::listDevices() {
  std::vector<DeviceInfo> out;
  if (freenectIsFakenect()) {
    // fakenect always says one device: list it only when its dump is usable.
    try {
      const std::string dir = checkFakenectDump();
      out.push_back({"0", "fakenect replay of '" + dir + "' (no hardware)"});
    } catch (const Error&) {
    }
    return out;
  }
  impl_->init();
  const int n = freenect_num_devices(impl_->ctx);
  // Serial numbers where the library can tell them (looked up at run time:
  // fakenect, which may stand in for the library, lacks the call).
  using ListFn = int (*)(freenect_context*, freenect_device_attributes**);
  using FreeFn = void (*)(freenect_device_attributes*);
  auto list = reinterpret_cast<ListFn>(dlsym(RTLD_DEFAULT, "freenect_list_device_attributes"));
  auto release = reinterpret_cast<FreeFn>(dlsym(RTLD_DEFAULT, "freenect_free_device_attributes"));
  std::vector<std::string> serials;
  if (list && release) {
    freenect_device_attributes* attrs = nullptr;
    if (list(impl_->ctx, &attrs) >= 0) {
      for (auto* a = attrs; a; a = a->next) serials.push_back(a->camera_serial ? a->camera_serial : "");
      release(attrs);
    }
  }
  for (int i = 0; i < n; ++i)
    out.push_back({std::to_string(i),
                   "Kinect v1" + (i < static_cast<int>(serials.size()) && !serials[i].empty() ? " serial " + serials[i]
                                                                                              : std::string())});
  return out;
}

void FreenectSource::open(const std::string& uri) {
  if (impl_->dev) throw Error("the Kinect is already open");
  int index = 0;
  if (!uri.empty()) {
    if (uri.find_first_not_of("0123456789") != std::string::npos || uri.size() > 3)
      throw Error("--device for freenect is the Kinect's number (0, 1, ...), got '" + uri + "'");
    index = std::stoi(uri);
  }
  impl_->init();
  const int n = freenect_num_devices(impl_->ctx);
  if (index >= n)
    throw Error("no Kinect v1 number " + std::to_string(index) + ": libfreenect sees " + std::to_string(n) +
                " (connected, and the udev rule of libfreenect0.5 lets you use it?)");
  if (freenect_open_device(impl_->ctx, &impl_->dev, index) < 0 || !impl_->dev) {
    impl_->dev = nullptr;
    throw Error("cannot open Kinect v1 number " + std::to_string(index) +
                " (in use, or no permission on its USB device)");
  }
  freenect_set_user(impl_->dev, impl_.get());
  impl_->opened = std::chrono::steady_clock::now();
  // Registered depth in millimetres where the library computes it; the raw
  // disparity (fakenect has only that) is converted and aligned by us.
  impl_->registered = findDepthMode(FREENECT_DEPTH_REGISTERED, impl_->depthMode);
  if (!impl_->registered && !findDepthMode(FREENECT_DEPTH_11BIT, impl_->depthMode))
    throw Error("libfreenect offers neither registered nor 11-bit depth at 640 x 480");
  bool video = false;
  for (int i = 0; i < freenect_get_video_mode_count() && !video; ++i) {
    const freenect_frame_mode m = freenect_get_video_mode(i);
    if (m.is_valid && m.video_format == FREENECT_VIDEO_RGB && m.resolution == FREENECT_RESOLUTION_MEDIUM) {
      impl_->videoMode = m;
      video = true;
    }
  }
  if (!video) throw Error("libfreenect offers no 640 x 480 RGB video");
  if (freenect_set_depth_mode(impl_->dev, impl_->depthMode) < 0 ||
      freenect_set_video_mode(impl_->dev, impl_->videoMode) < 0)
    throw Error("the Kinect refused the depth or video mode");
  freenect_set_depth_callback(impl_->dev, onDepth);
  freenect_set_video_callback(impl_->dev, onVideo);
}

std::vector<VideoMode> FreenectSource::videoModes() const {
  if (!impl_->dev) return {};
  return {{impl_->depthMode.width, impl_->depthMode.height, impl_->depthMode.framerate}};
}

void FreenectSource::start() {
  if (!impl_->dev) throw Error("open the Kinect before starting it");
  if (impl_->started) return;
  if (freenect_start_depth(impl_->dev) < 0 || freenect_start_video(impl_->dev) < 0)
    throw Error("the Kinect's depth or video stream did not start");
  impl_->started = true;
}

void FreenectSource::stop() {
  if (!impl_->started) return;
  freenect_stop_depth(impl_->dev);
  freenect_stop_video(impl_->dev);
  impl_->started = false;
}

GrabResult FreenectSource::grab(RgbdFrame& f) {
  if (!impl_->started) return {false, "the Kinect is not started"};
  impl_->newDepth = impl_->newVideo = false;
  // The library calls back from inside process_events: a new depth and a new
  // colour image make a frame.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!(impl_->newDepth && impl_->newVideo)) {
    if (freenect_process_events(impl_->ctx) < 0) {
      if (freenectIsFakenect()) return GrabResult{false, "the end of the fakenect dump", true};
      return {false, "libfreenect lost the Kinect (unplugged?)"};
    }
    if (std::chrono::steady_clock::now() > deadline)
      return {false, "the Kinect sent no depth and colour frame for 2 s (unplugged?)"};
  }
  const int W = impl_->depthMode.width, H = impl_->depthMode.height;
  f.color_intrinsics = kinectV1ColorIntrinsics();
  f.color.resize(static_cast<std::size_t>(impl_->videoMode.width) * impl_->videoMode.height);
  for (std::size_t i = 0; i < f.color.size(); ++i)
    f.color[i] = Rgb{impl_->video[3 * i], impl_->video[3 * i + 1], impl_->video[3 * i + 2]};
  f.depth_scale = 0.001;
  f.depth.resize(static_cast<std::size_t>(W) * H);
  if (impl_->registered) {
    // Millimetres, seen from the colour camera (FREENECT_DEPTH_MM_NO_VALUE is 0).
    f.depth = impl_->depth;
    f.depth_intrinsics = registeredDepthIntrinsics(f.color_intrinsics, W, H);
    f.depth_to_color = Eigen::Isometry3d::Identity();
  } else {
    for (std::size_t i = 0; i < f.depth.size(); ++i)
      f.depth[i] = static_cast<std::uint16_t>(std::lround(1000.0 * kinectV1RawToMetres(impl_->depth[i] & 0x07ff)));
    f.depth_intrinsics = kinectV1DepthIntrinsics();
    f.depth_to_color = kinectV1DepthToColor();
  }
  // The device's own timestamps have no documented unit: the host's clock since open.
  f.timestamp_us = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - impl_->opened).count());
  try {
    checkFrameLayout(f);
  } catch (const Error& e) {
    return {false, std::string("libfreenect delivered an inconsistent frame: ") + e.what()};
  }
  return {};
}

}  // namespace seamline::capture
