#include "capture/frame_processing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cloud_io.h"
#include "core/errors.h"

namespace seamline::capture {

void checkFrameLayout(const RgbdFrame& f) {
  const Intrinsics& d = f.depth_intrinsics;
  const Intrinsics& c = f.color_intrinsics;
  if (d.width <= 0 || d.height <= 0 || f.depth.size() != static_cast<std::size_t>(d.width) * d.height)
    throw Error("a frame's depth image has " + std::to_string(f.depth.size()) + " pixels, its intrinsics say " +
                std::to_string(d.width) + "x" + std::to_string(d.height));
  if (!f.color.empty() &&
      (c.width <= 0 || c.height <= 0 || f.color.size() != static_cast<std::size_t>(c.width) * c.height))
    throw Error("a frame's colour image has " + std::to_string(f.color.size()) + " pixels, its intrinsics say " +
                std::to_string(c.width) + "x" + std::to_string(c.height));
}

Intrinsics registeredDepthIntrinsics(const Intrinsics& c, int width, int height) {
  const double sx = double(width) / c.width, sy = double(height) / c.height;
  // Pixel centres: u' + 0.5 = (u + 0.5) s.
  return Intrinsics{width, height, c.fx * sx, c.fy * sy, (c.cx + 0.5) * sx - 0.5, (c.cy + 0.5) * sy - 0.5};
}

Eigen::Vector3d deproject(const Intrinsics& k, double u, double v, double depth_m) {
  return {depth_m * (u - k.cx) / k.fx, depth_m * (v - k.cy) / k.fy, depth_m};
}

std::vector<std::uint16_t> alignDepthToColor(const RgbdFrame& f) {
  checkFrameLayout(f);
  const Intrinsics& c0 = f.color_intrinsics;
  if (c0.width <= 0 || c0.height <= 0) throw Error("a frame's colour intrinsics have no size");
  const Intrinsics& d = f.depth_intrinsics;
  const Intrinsics& c = f.color_intrinsics;
  std::vector<std::uint16_t> out(static_cast<std::size_t>(c.width) * c.height, 0);
  for (int v = 0; v < d.height; ++v)
    for (int u = 0; u < d.width; ++u) {
      const std::uint16_t raw = f.depth[static_cast<std::size_t>(v) * d.width + u];
      if (raw == 0) continue;
      const Eigen::Vector3d p = f.depth_to_color * deproject(d, u, v, raw * f.depth_scale);
      if (p.z() <= 0) continue;
      const int cu = static_cast<int>(std::lround(c.fx * p.x() / p.z() + c.cx));
      const int cv = static_cast<int>(std::lround(c.fy * p.y() / p.z() + c.cy));
      if (cu < 0 || cv < 0 || cu >= c.width || cv >= c.height) continue;
      const double units = std::round(p.z() / f.depth_scale);
      if (units < 1 || units > 65535) continue;
      std::uint16_t& slot = out[static_cast<std::size_t>(cv) * c.width + cu];
      const auto z = static_cast<std::uint16_t>(units);
      if (slot == 0 || z < slot) slot = z;
    }
  return out;
}

PointCloud frameToCloud(const RgbdFrame& f, const CloudOptions& o) {
  checkFrameLayout(f);
  const bool colour = !f.color.empty();
  const bool align = colour && o.align_to_color;
  const Intrinsics& k = align ? f.color_intrinsics : f.depth_intrinsics;
  const std::vector<std::uint16_t> aligned = align ? alignDepthToColor(f) : std::vector<std::uint16_t>{};
  const std::vector<std::uint16_t>& depth = align ? aligned : f.depth;
  if (depth.size() != static_cast<std::size_t>(k.width) * k.height)
    throw Error("a frame's depth image does not match its intrinsics");
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(k.width);
  cloud.height = static_cast<std::uint32_t>(k.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points.assign(depth.size(), Eigen::Vector3f(nan, nan, nan));
  // Colour is per depth pixel only when the images match (aligned, or the same size).
  const bool perPixelColour = colour && (align || f.color.size() == depth.size());
  if (perPixelColour) cloud.colors.assign(depth.size(), Rgb{});
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      if (depth[i] == 0) continue;
      const double z = depth[i] * f.depth_scale;
      if (o.clip_distance > 0 && z > o.clip_distance) continue;
      cloud.points[i] = deproject(k, u, v, z).cast<float>();
      if (perPixelColour) cloud.colors[i] = f.color[i];
    }
  return cloud;
}

MergeMode parseMergeMode(const std::string& text) {
  if (text == "median") return MergeMode::Median;
  if (text == "concat") return MergeMode::Concat;
  throw Error("the merge of frames must be median or concat, got '" + text + "'");
}

RgbdFrame medianFrame(const std::vector<RgbdFrame>& frames) {
  if (frames.empty()) throw Error("no frames to merge");
  for (const auto& f : frames) checkFrameLayout(f);
  RgbdFrame out = frames.back();
  const std::size_t n = out.depth.size();
  for (const auto& f : frames)
    if (f.depth.size() != n || f.depth_scale != out.depth_scale)
      throw Error("frames to merge differ in size or depth scale");
  std::vector<std::uint16_t> values;
  values.reserve(frames.size());
  for (std::size_t i = 0; i < n; ++i) {
    values.clear();
    for (const auto& f : frames)
      if (f.depth[i] != 0) values.push_back(f.depth[i]);
    // A pixel seen in fewer than half the frames is a flicker, not a surface.
    if (values.size() * 2 < frames.size()) {
      out.depth[i] = 0;
      continue;
    }
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + mid, values.end());
    if (values.size() % 2 == 1) {
      out.depth[i] = values[mid];
    } else {
      const std::uint16_t hi = values[mid];
      const std::uint16_t lo = *std::max_element(values.begin(), values.begin() + mid);
      out.depth[i] = static_cast<std::uint16_t>((std::uint32_t(lo) + hi + 1) / 2);
    }
  }
  return out;
}

PointCloud mergeFrames(const std::vector<RgbdFrame>& frames, MergeMode mode, const CloudOptions& options) {
  if (frames.empty()) throw Error("no frames captured");
  if (mode == MergeMode::Median) return frameToCloud(medianFrame(frames), options);
  // Concatenated frames are no image any more: keep only the points with a depth.
  std::vector<PointCloud> clouds;
  for (const auto& f : frames) {
    const PointCloud c = frameToCloud(f, options);
    PointCloud valid;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!isFinite(c.points[i])) continue;
      valid.points.push_back(c.points[i]);
      if (c.hasColor()) valid.colors.push_back(c.colors[i]);
    }
    valid.width = static_cast<std::uint32_t>(valid.size());
    clouds.push_back(std::move(valid));
  }
  return concatenateClouds(std::move(clouds));
}

}  // namespace seamline::capture
