#include "capture/openni2/openni2_source.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include <sys/stat.h>

#include <OpenNI.h>

#include "capture/frame_processing.h"
#include "core/errors.h"

namespace seamline::capture {

namespace {

void ensureRuntime() {
  static std::once_flag once;
  static openni::Status status = openni::STATUS_OK;
  std::call_once(once, [] { status = openni::OpenNI::initialize(); });
  if (status != openni::STATUS_OK)
    throw Error(std::string("the OpenNI2 runtime did not start: ") + openni::OpenNI::getExtendedError());
}

Intrinsics intrinsicsOf(openni::VideoStream& s) {
  const openni::VideoMode m = s.getVideoMode();
  Intrinsics k;
  k.width = m.getResolutionX();
  k.height = m.getResolutionY();
  const double hfov = s.getHorizontalFieldOfView(), vfov = s.getVerticalFieldOfView();
  // The pinhole from the field of view; the Kinect's nominal 525 px at 640 when the
  // driver reports none (the Dummy device reports 0).
  k.fx = hfov > 0.1 ? k.width / (2 * std::tan(hfov / 2)) : 525.0 * k.width / 640.0;
  k.fy = vfov > 0.1 ? k.height / (2 * std::tan(vfov / 2)) : k.fx;
  k.cx = (k.width - 1) / 2.0;
  k.cy = (k.height - 1) / 2.0;
  return k;
}

bool isMetricDepth(openni::PixelFormat f) {
  return f == openni::PIXEL_FORMAT_DEPTH_1_MM || f == openni::PIXEL_FORMAT_DEPTH_100_UM;
}

bool isOniFile(const std::string& uri) {
  return uri.size() > 4 && (uri.compare(uri.size() - 4, 4, ".oni") == 0 || uri.compare(uri.size() - 4, 4, ".ONI") == 0);
}

// The URIs Debian's Dummy driver answers to (its tryDevice()).
bool isTestDevice(const std::string& uri) { return uri == "Dummy" || uri == "Oz" || uri == "PingPong"; }

// Debian's OniFile player (2.2) drops every frame of a recorded stream that has
// no cropping property: PlayerStream::OnNewDataCallback reads it and returns when
// it is missing. openni::Recorder writes the property only for a stream that has
// one (PrimeSense devices do; the Dummy device does not).
bool hasCroppingProperty(openni::VideoStream& s) {
  OniCropping cropping;
  return s.getProperty<OniCropping>(openni::STREAM_PROPERTY_CROPPING, &cropping) == openni::STATUS_OK;
}

// Waits at most 2 s (no hang on a recording that delivers nothing). Waiting
// also triggers the next frame of a recording played in manual mode.
bool waitForFrame(openni::VideoStream& s) {
  openni::VideoStream* streams[] = {&s};
  int ready = -1;
  return openni::OpenNI::waitForAnyStream(streams, 1, &ready, 2000) == openni::STATUS_OK;
}

void copyDepth(const openni::VideoFrameRef& d, RgbdFrame& f) {
  f.depth.resize(static_cast<std::size_t>(d.getWidth()) * d.getHeight());
  for (int v = 0; v < d.getHeight(); ++v) {
    const auto* row = reinterpret_cast<const std::uint16_t*>(static_cast<const char*>(d.getData()) +
                                                             static_cast<std::size_t>(v) * d.getStrideInBytes());
    std::copy(row, row + d.getWidth(), f.depth.begin() + static_cast<std::ptrdiff_t>(v) * d.getWidth());
  }
}

void copyColor(const openni::VideoFrameRef& c, RgbdFrame& f) {
  f.color.resize(static_cast<std::size_t>(c.getWidth()) * c.getHeight());
  for (int v = 0; v < c.getHeight(); ++v) {
    const auto* row = reinterpret_cast<const std::uint8_t*>(static_cast<const char*>(c.getData()) +
                                                            static_cast<std::size_t>(v) * c.getStrideInBytes());
    for (int u = 0; u < c.getWidth(); ++u)
      f.color[static_cast<std::size_t>(v) * c.getWidth() + u] = Rgb{row[3 * u], row[3 * u + 1], row[3 * u + 2]};
  }
}

}  // namespace

struct OpenNI2Source::Impl {
  openni::Device device;
  openni::VideoStream depth, color;
  bool hasColor = false, open = false, started = false;
  bool streaming = false;   // the driver's streams run (from the first start to the destructor or a recording's end)
  bool registered = false;  // the device aligns depth to colour itself
  bool file = false;        // an .oni recording played by the OniFile driver
  int fileFrames = 0, framesRead = 0;
  bool endStopped = false;  // the streams of a played recording stopped at its end
  std::chrono::steady_clock::time_point openedAt;

  void closeDevice() {
    // Debian's OniFile player thread marks itself running once it has started:
    // a player closed before that runs on, and close() waits 3 s for it, then
    // kills it (seen in 3 of 10 recordings refused at open). A tenth of a second
    // after the open it has started.
    if (file) std::this_thread::sleep_until(openedAt + std::chrono::milliseconds(100));
    device.close();
  }
};

OpenNI2Source::OpenNI2Source() : impl_(std::make_unique<Impl>()) {}

OpenNI2Source::~OpenNI2Source() {
  // Streams stopped, destroyed and the device closed in this order, always.
  if (impl_->streaming) {
    impl_->depth.stop();
    if (impl_->hasColor) impl_->color.stop();
    // stop() does not join the driver's frame threads (seen with the Dummy
    // driver: its thread sleeps a frame, then touches the stream); destroying the
    // stream under it crashes. A quarter second (7 frame periods) lets it notice
    // and end even on a loaded machine.
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  if (impl_->open) {
    impl_->depth.destroy();
    if (impl_->hasColor) impl_->color.destroy();
    impl_->closeDevice();
  }
}

std::vector<DeviceInfo> OpenNI2Source::listDevices() {
  ensureRuntime();
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<DeviceInfo> all;
  for (int i = 0; i < list.getSize(); ++i)
    all.push_back({list[i].getUri(), std::string(list[i].getVendor()) + " " + list[i].getName()});
  return connectedOpenNI2Devices(all);
}

std::vector<DeviceInfo> connectedOpenNI2Devices(const std::vector<DeviceInfo>& enumerated) {
  std::vector<DeviceInfo> out;
  for (const auto& d : enumerated)
    if (!isTestDevice(d.uri) && !isOniFile(d.uri)) out.push_back(d);
  return out;
}

void OpenNI2Source::open(const std::string& uri) {
  ensureRuntime();
  if (impl_->open) throw Error("the OpenNI2 device is already open");
  const char* target = uri.empty() ? openni::ANY_DEVICE : uri.c_str();
  impl_->file = isOniFile(uri);
  if (impl_->file) {
    struct stat st {};
    if (stat(uri.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw Error("the OpenNI2 recording '" + uri + "' does not exist or is not a file");
  }
  if (impl_->device.open(target) != openni::STATUS_OK)
    throw Error("cannot open OpenNI2 device '" + (uri.empty() ? std::string("(any)") : uri) +
                "': " + openni::OpenNI::getExtendedError() + " (the list of devices shows what is connected)");
  impl_->openedAt = std::chrono::steady_clock::now();
  if (impl_->depth.create(impl_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    impl_->closeDevice();
    throw Error("the OpenNI2 device has no depth stream: " + std::string(openni::OpenNI::getExtendedError()));
  }
  if (impl_->file && !hasCroppingProperty(impl_->depth)) {
    impl_->depth.destroy();
    impl_->closeDevice();
    throw Error("the OpenNI2 recording '" + uri +
                "' cannot be played: its depth stream was recorded without the cropping property, and "
                "Debian's OpenNI2 player drops every frame of such a stream (recordings of OpenNI2's Dummy "
                "device are like this; PrimeSense devices record the property)");
  }
  impl_->hasColor = impl_->device.hasSensor(openni::SENSOR_COLOR) &&
                    impl_->color.create(impl_->device, openni::SENSOR_COLOR) == openni::STATUS_OK;
  if (impl_->hasColor && impl_->file && !hasCroppingProperty(impl_->color)) {
    // Its frames would never come (see hasCroppingProperty): depth plays alone.
    impl_->color.destroy();
    impl_->hasColor = false;
  }
  if (impl_->hasColor && impl_->device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR))
    impl_->registered =
        impl_->device.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) == openni::STATUS_OK;
  if (impl_->file) {
    // A recording plays once, from its start, frame after frame: in manual mode
    // (speed -1) the player hands over the next frame when a wait asks for it,
    // so none is lost before start() or while a slow consumer works. At speed 0
    // it runs ahead and a stream keeps only its newest frame (1 of 5 seen).
    if (openni::PlaybackControl* pc = impl_->device.getPlaybackControl()) {
      pc->setRepeatEnabled(false);
      pc->setSpeed(-1.0f);
      impl_->fileFrames = pc->getNumberOfFrames(impl_->depth);
    }
  }
  impl_->open = true;
}

std::vector<VideoMode> OpenNI2Source::videoModes() const {
  std::vector<VideoMode> out;
  if (!impl_->open) return out;
  const openni::SensorInfo& info = impl_->depth.getSensorInfo();
  const auto& modes = info.getSupportedVideoModes();
  for (int i = 0; i < modes.getSize(); ++i) {
    if (!isMetricDepth(modes[i].getPixelFormat())) continue;  // grab() reads millimetres or 100 um only
    const VideoMode m{modes[i].getResolutionX(), modes[i].getResolutionY(), modes[i].getFps()};
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

void OpenNI2Source::setVideoMode(const VideoMode& mode) {
  if (!impl_->open) throw Error("open an OpenNI2 device before choosing its video mode");
  if (impl_->streaming)
    throw Error(
        "the OpenNI2 streams already run: the video mode is chosen before the first start "
        "(restarting a stream crashes Debian's OpenNI2)");
  const auto& modes = impl_->depth.getSensorInfo().getSupportedVideoModes();
  int pick = -1;
  for (int i = 0; i < modes.getSize(); ++i) {
    if (!isMetricDepth(modes[i].getPixelFormat()) || modes[i].getResolutionX() != mode.width ||
        modes[i].getResolutionY() != mode.height || modes[i].getFps() != mode.fps)
      continue;
    // Millimetres where the device has both: the unit every other backend uses.
    if (pick < 0 || modes[i].getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_1_MM) pick = i;
  }
  if (pick < 0) CaptureSource::setVideoMode(mode);  // throws, naming the modes there are
  // The mode the stream already has is not set again: Debian's Dummy driver
  // refuses every setProperty, also of its one mode.
  const openni::VideoMode current = impl_->depth.getVideoMode();
  const bool same = current.getResolutionX() == mode.width && current.getResolutionY() == mode.height &&
                    current.getFps() == mode.fps && isMetricDepth(current.getPixelFormat());
  if (!same && impl_->depth.setVideoMode(modes[pick]) != openni::STATUS_OK)
    throw Error("the OpenNI2 device refused the depth mode " + formatVideoMode(mode) + ": " +
                openni::OpenNI::getExtendedError());
  if (!impl_->hasColor) return;
  // Colour of the same size and rate where there is one; otherwise it keeps its
  // own mode (registration and alignment map depth into it either way).
  const auto& colorModes = impl_->color.getSensorInfo().getSupportedVideoModes();
  const openni::VideoMode currentColor = impl_->color.getVideoMode();
  if (currentColor.getResolutionX() == mode.width && currentColor.getResolutionY() == mode.height &&
      currentColor.getFps() == mode.fps && currentColor.getPixelFormat() == openni::PIXEL_FORMAT_RGB888)
    return;
  for (int i = 0; i < colorModes.getSize(); ++i)
    if (colorModes[i].getPixelFormat() == openni::PIXEL_FORMAT_RGB888 && colorModes[i].getResolutionX() == mode.width &&
        colorModes[i].getResolutionY() == mode.height && colorModes[i].getFps() == mode.fps) {
      impl_->color.setVideoMode(colorModes[i]);
      break;
    }
}

void OpenNI2Source::start() {
  if (!impl_->open) throw Error("open an OpenNI2 device before starting it");
  if (impl_->started) return;
  if (!impl_->streaming) {
    if (impl_->depth.start() != openni::STATUS_OK)
      throw Error("the depth stream did not start: " + std::string(openni::OpenNI::getExtendedError()));
    if (impl_->hasColor && impl_->color.start() != openni::STATUS_OK) impl_->hasColor = false;
    impl_->streaming = true;
  }
  impl_->started = true;
}

void OpenNI2Source::stop() {
  // A pause: the driver's streams keep running until the destructor. Restarting
  // a stream crashes Debian's OpenNI2 Dummy driver (its old frame thread outlives
  // the stream), and a live preview resumes faster this way.
  impl_->started = false;
}

GrabResult OpenNI2Source::grab(RgbdFrame& f) {
  if (!impl_->started) return {false, "the OpenNI2 device is not started"};
  if (impl_->endStopped || (impl_->file && impl_->fileFrames > 0 && impl_->framesRead >= impl_->fileFrames))
    return endOfRecording();
  if (!waitForFrame(impl_->depth)) {
    // A recording whose frame count the driver did not tell ends this way.
    if (impl_->file && impl_->framesRead > 0) return endOfRecording();
    if (impl_->file) return {false, "the OpenNI2 recording delivered no frame in 2 s (its player could not read it)"};
    return {false, "the OpenNI2 device sent no depth frame for 2 s (unplugged?): " +
                       std::string(openni::OpenNI::getExtendedError())};
  }
  openni::VideoFrameRef d;
  if (impl_->depth.readFrame(&d) != openni::STATUS_OK || !d.isValid())
    return {false, "reading a depth frame failed: " + std::string(openni::OpenNI::getExtendedError())};
  ++impl_->framesRead;
  f.depth_intrinsics = intrinsicsOf(impl_->depth);
  f.depth_intrinsics.width = d.getWidth();
  f.depth_intrinsics.height = d.getHeight();
  const openni::PixelFormat fmt = d.getVideoMode().getPixelFormat();
  f.depth_scale = fmt == openni::PIXEL_FORMAT_DEPTH_100_UM ? 0.0001 : 0.001;
  copyDepth(d, f);
  f.timestamp_us = d.getTimestamp();
  f.color.clear();
  f.color_intrinsics = f.depth_intrinsics;
  f.depth_to_color = Eigen::Isometry3d::Identity();  // registered by the device, or unknown
  openni::VideoFrameRef c;
  // Waited for like depth: a recording plays its colour frame only when asked.
  if (impl_->hasColor && waitForFrame(impl_->color) && impl_->color.readFrame(&c) == openni::STATUS_OK && c.isValid() &&
      c.getVideoMode().getPixelFormat() == openni::PIXEL_FORMAT_RGB888) {
    f.color_intrinsics = intrinsicsOf(impl_->color);
    f.color_intrinsics.width = c.getWidth();
    f.color_intrinsics.height = c.getHeight();
    copyColor(c, f);
    // Registered depth is seen from the colour camera, at its own resolution
    // (the buffer keeps the depth size when the colour image is larger).
    if (impl_->registered)
      f.depth_intrinsics = registeredDepthIntrinsics(f.color_intrinsics, d.getWidth(), d.getHeight());
  }
  try {
    checkFrameLayout(f);
  } catch (const Error& e) {
    return {false, std::string("the OpenNI2 driver delivered an inconsistent frame: ") + e.what()};
  }
  return {};
}

GrabResult OpenNI2Source::endOfRecording() {
  // Stopped streams idle the player's thread, which otherwise spins on a whole
  // core from the end of the file until the device closes (PlayerDevice::MainLoop
  // reads on from a closed file). A recording is never started again.
  if (impl_->streaming && !impl_->endStopped) {
    impl_->depth.stop();
    if (impl_->hasColor) impl_->color.stop();
    impl_->endStopped = true;
  }
  return GrabResult{false, "the end of the OpenNI2 recording", true};
}

}  // namespace seamline::capture
