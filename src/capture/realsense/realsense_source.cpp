#include "capture/realsense/realsense_source.h"

#include <cstring>

#include <librealsense2/rs.hpp>

#include "core/errors.h"

namespace seamline::capture {

namespace {
// 848x480 is the D435's best depth mode (the thesis); colour at the same size.
constexpr int kWidth = 848, kHeight = 480, kFps = 30;

Intrinsics toIntrinsics(const rs2_intrinsics& i) { return Intrinsics{i.width, i.height, i.fx, i.fy, i.ppx, i.ppy}; }
}  // namespace

struct RealSenseSource::Impl {
  rs2::context context;
  rs2::pipeline pipeline{context};
  rs2::config config;
  bool open = false, started = false;
  Intrinsics depth, color;
  Eigen::Isometry3d depthToColor = Eigen::Isometry3d::Identity();
  double depthScale = 0.001;
};

RealSenseSource::RealSenseSource() : impl_(std::make_unique<Impl>()) {}
RealSenseSource::~RealSenseSource() { stop(); }

std::vector<DeviceInfo> RealSenseSource::listDevices() {
  std::vector<DeviceInfo> out;
  try {
    for (auto&& dev : impl_->context.query_devices())
      out.push_back({dev.get_info(RS2_CAMERA_INFO_SERIAL_NUMBER), dev.get_info(RS2_CAMERA_INFO_NAME)});
  } catch (const rs2::error& e) {
    throw Error(std::string("RealSense: ") + e.what());
  }
  return out;
}

void RealSenseSource::open(const std::string& uri) {
  try {
    impl_->config = rs2::config();
    if (!uri.empty()) impl_->config.enable_device(uri);
    impl_->config.enable_stream(RS2_STREAM_DEPTH, kWidth, kHeight, RS2_FORMAT_Z16, kFps);
    impl_->config.enable_stream(RS2_STREAM_COLOR, kWidth, kHeight, RS2_FORMAT_RGB8, kFps);
    if (!impl_->config.can_resolve(impl_->pipeline))
      throw Error("no RealSense camera '" + (uri.empty() ? std::string("(any)") : uri) +
                  "' with 848x480 depth and colour at 30 fps (the list of devices shows the cameras)");
    impl_->open = true;
  } catch (const rs2::error& e) {
    throw Error(std::string("RealSense: ") + e.what());
  }
}

std::vector<VideoMode> RealSenseSource::videoModes() const { return {{kWidth, kHeight, kFps}}; }

void RealSenseSource::start() {
  if (!impl_->open) throw Error("open a RealSense camera before starting it");
  if (impl_->started) return;
  try {
    rs2::pipeline_profile profile = impl_->pipeline.start(impl_->config);
    impl_->depthScale = profile.get_device().first<rs2::depth_sensor>().get_depth_scale();
    const auto d = profile.get_stream(RS2_STREAM_DEPTH).as<rs2::video_stream_profile>();
    const auto c = profile.get_stream(RS2_STREAM_COLOR).as<rs2::video_stream_profile>();
    impl_->depth = toIntrinsics(d.get_intrinsics());
    impl_->color = toIntrinsics(c.get_intrinsics());
    const rs2_extrinsics e = d.get_extrinsics_to(c);
    Eigen::Matrix3d R;
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) R(row, col) = e.rotation[col * 3 + row];  // column-major
    impl_->depthToColor.linear() = R;
    impl_->depthToColor.translation() = Eigen::Vector3d(e.translation[0], e.translation[1], e.translation[2]);
    impl_->started = true;
  } catch (const rs2::error& e) {
    throw Error(std::string("RealSense did not start: ") + e.what());
  }
}

void RealSenseSource::stop() {
  if (!impl_->started) return;
  try {
    impl_->pipeline.stop();
  } catch (const rs2::error&) {
  }
  impl_->started = false;
}

GrabResult RealSenseSource::grab(RgbdFrame& f) {
  if (!impl_->started) return {false, "the RealSense camera is not started"};
  try {
    rs2::frameset frames;
    if (!impl_->pipeline.try_wait_for_frames(&frames, 2000))
      return {false, "the RealSense camera sent no frame for 2 s (unplugged?)"};
    const rs2::depth_frame d = frames.get_depth_frame();
    const rs2::video_frame c = frames.get_color_frame();
    f.depth_intrinsics = impl_->depth;
    f.color_intrinsics = impl_->color;
    f.depth_to_color = impl_->depthToColor;
    f.depth_scale = impl_->depthScale;
    f.depth.resize(static_cast<std::size_t>(d.get_width()) * d.get_height());
    for (int v = 0; v < d.get_height(); ++v)
      std::memcpy(f.depth.data() + static_cast<std::size_t>(v) * d.get_width(),
                  static_cast<const char*>(d.get_data()) + static_cast<std::size_t>(v) * d.get_stride_in_bytes(),
                  static_cast<std::size_t>(d.get_width()) * 2);
    f.color.resize(static_cast<std::size_t>(c.get_width()) * c.get_height());
    for (int v = 0; v < c.get_height(); ++v) {
      const auto* row =
          static_cast<const std::uint8_t*>(c.get_data()) + static_cast<std::size_t>(v) * c.get_stride_in_bytes();
      for (int u = 0; u < c.get_width(); ++u)
        f.color[static_cast<std::size_t>(v) * c.get_width() + u] = Rgb{row[3 * u], row[3 * u + 1], row[3 * u + 2]};
    }
    f.timestamp_us = static_cast<std::uint64_t>(d.get_timestamp() * 1000.0);
    return {};
  } catch (const rs2::error& e) {
    return {false, std::string("RealSense: ") + e.what()};
  }
}

}  // namespace seamline::capture
