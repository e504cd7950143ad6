#include "seam/color_mask.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/errors.h"
#include "core/grid_key.h"

namespace seamline::seam {

void rgbToHsv(const Rgb& c, int& h, int& s, int& v) {
  // OpenCV's own 8-bit arithmetic (cvtColor RGB2HSV: fixed point with 12
  // fraction bits and its rounded reciprocal tables), because the thresholds are
  // defined by it: exact rounding differs from it in the hue of 1.65 % of all colours.
  constexpr int kShift = 12;
  struct Tables {
    int sdiv[256], hdiv[256];
    Tables() {
      sdiv[0] = hdiv[0] = 0;
      for (int i = 1; i < 256; ++i) {
        sdiv[i] = static_cast<int>(std::lround((255 << kShift) / (1.0 * i)));
        hdiv[i] = static_cast<int>(std::lround((180 << kShift) / (6.0 * i)));
      }
    }
  };
  static const Tables t;
  const int r = c.r, g = c.g, b = c.b;
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const int diff = mx - mn;
  v = mx;
  s = (diff * t.sdiv[mx] + (1 << (kShift - 1))) >> kShift;
  int hh;
  if (mx == r)
    hh = g - b;
  else if (mx == g)
    hh = b - r + 2 * diff;
  else
    hh = r - g + 4 * diff;
  hh = (hh * t.hdiv[diff] + (1 << (kShift - 1))) >> kShift;
  if (hh < 0) hh += 180;
  h = hh;
}

namespace {

bool matchesRgb(const Rgb& c, const SeamParams& p) {
  return c.r >= p.red.min && c.r <= p.red.max && c.g >= p.green.min && c.g <= p.green.max && c.b >= p.blue.min &&
         c.b <= p.blue.max;
}

bool matchesHsv(const Rgb& c, const SeamParams& p) {
  // Value and saturation first, in integers: most pixels (dark steel) stop here.
  const int mx = std::max({int(c.r), int(c.g), int(c.b)}), mn = std::min({int(c.r), int(c.g), int(c.b)});
  if (mx < p.val.min || mx > p.val.max) return false;
  // Saturation * max, exactly; OpenCV's fixed point stays within 1 of its
  // rounding, so only colours more than 1 outside the limits stop here.
  const int span = (mx - mn) * 255;
  if (span < (p.sat.min - 1) * mx || span > (p.sat.max + 1) * mx) return false;
  int h, s, v;
  rgbToHsv(c, h, s, v);
  if (s < p.sat.min || s > p.sat.max) return false;
  // 180 is 0 again: the thesis' red row is 160-180.
  const int lo = p.hue.min % 180, hi = p.hue.max;
  if (p.hue.min <= p.hue.max) return (h >= p.hue.min && h <= hi) || (hi >= 180 && h <= hi - 180);
  return h >= lo || h <= hi;  // wraps around red
}

}  // namespace

bool colourMatches(const Rgb& c, const SeamParams& p) {
  return p.color_space == ColorSpace::Rgb ? matchesRgb(c, p) : matchesHsv(c, p);
}

std::vector<std::uint8_t> colourMask(const PointCloud& cloud, const SeamParams& p) {
  if (!cloud.hasColor()) throw Error("the cloud has no colour field: colour-marked seams need an RGB-D capture");
  std::vector<std::uint8_t> mask(cloud.size(), 0);
  const bool rgb = p.color_space == ColorSpace::Rgb;
  const double clip2 = p.clip_distance * p.clip_distance;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& q = cloud.points[i];
    if (!isFinite(q)) continue;
    if (p.clip_distance > 0 && (q - cloud.sensor_origin).squaredNorm() > clip2) continue;
    mask[i] = (rgb ? matchesRgb(cloud.colors[i], p) : matchesHsv(cloud.colors[i], p)) ? 1 : 0;
  }
  return mask;
}

SeamParams rangesAround(const Rgb& picked, const SeamParams& base) {
  SeamParams p = base;
  if (p.color_space == ColorSpace::Rgb) {
    auto around = [](int c) { return IntRange{std::max(0, c - 40), std::min(255, c + 40)}; };
    p.red = around(picked.r);
    p.green = around(picked.g);
    p.blue = around(picked.b);
    return p;
  }
  int h, s, v;
  rgbToHsv(picked, h, s, v);
  (void)v;
  p.hue = IntRange{(h + 170) % 180, (h + 10) % 180};
  // Not wrapping around red: an ordinary range (min <= max), so that it reads as such.
  if (h >= 10 && h <= 169) p.hue = IntRange{h - 10, h + 10};
  p.sat = IntRange{std::max(30, s - 80), 255};
  p.val = IntRange{0, 255};
  return p;
}

Rgb colourAround(const PointCloud& cloud, std::size_t index, int radius_px) {
  if (!cloud.hasColor() || index >= cloud.size()) throw Error("no colour at that point");
  if (!cloud.isOrganized() || radius_px <= 0) return cloud.colors[index];
  const int W = static_cast<int>(cloud.width), H = static_cast<int>(cloud.height);
  const int x0 = static_cast<int>(index % cloud.width), y0 = static_cast<int>(index / cloud.width);
  std::vector<int> r, g, b;
  for (int y = std::max(0, y0 - radius_px); y <= std::min(H - 1, y0 + radius_px); ++y)
    for (int x = std::max(0, x0 - radius_px); x <= std::min(W - 1, x0 + radius_px); ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * cloud.width + static_cast<std::size_t>(x);
      if (!isFinite(cloud.points[i])) continue;
      r.push_back(cloud.colors[i].r);
      g.push_back(cloud.colors[i].g);
      b.push_back(cloud.colors[i].b);
    }
  if (r.empty()) return cloud.colors[index];
  auto median = [](std::vector<int>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return static_cast<std::uint8_t>(v[v.size() / 2]);
  };
  return Rgb{median(r), median(g), median(b)};
}

std::vector<std::uint32_t> keepBlob(const PointCloud& cloud, const std::vector<std::uint8_t>& mask, const SeamParams& p,
                                    std::size_t* blobs_found) {
  const std::size_t n = cloud.size();
  std::vector<std::int32_t> label(n, -1);
  std::vector<std::vector<std::uint32_t>> blobs;
  std::vector<std::uint32_t> stack;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  const double cell = p.link_distance;
  auto key = [&](const Eigen::Vector3f& q, int dx, int dy, int dz) {
    return cellKey(q.cast<double>(), cell, dx, dy, dz);
  };
  if (!cloud.isOrganized())
    for (std::uint32_t i = 0; i < n; ++i)
      if (mask[i]) cells[key(cloud.points[i], 0, 0, 0)].push_back(i);
  const int W = static_cast<int>(cloud.width), H = static_cast<int>(cloud.height);
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (!mask[seed] || label[seed] >= 0) continue;
    const auto id = static_cast<std::int32_t>(blobs.size());
    blobs.emplace_back();
    stack.assign(1, seed);
    label[seed] = id;
    while (!stack.empty()) {
      const std::uint32_t i = stack.back();
      stack.pop_back();
      blobs.back().push_back(i);
      auto visit = [&](std::uint32_t j) {
        if (mask[j] && label[j] < 0) {
          label[j] = id;
          stack.push_back(j);
        }
      };
      if (cloud.isOrganized()) {
        const int u = static_cast<int>(i % cloud.width), v = static_cast<int>(i / cloud.width);
        const int g = p.blob_gap_px;
        for (int dv = -g; dv <= g; ++dv)
          for (int du = -g; du <= g; ++du) {
            const int uu = u + du, vv = v + dv;
            if ((du || dv) && uu >= 0 && vv >= 0 && uu < W && vv < H) visit(static_cast<std::uint32_t>(vv * W + uu));
          }
      } else {
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              const auto it = cells.find(key(cloud.points[i], dx, dy, dz));
              if (it == cells.end()) continue;
              for (std::uint32_t j : it->second)
                if ((cloud.points[j] - cloud.points[i]).norm() <= cell) visit(j);
            }
      }
    }
  }
  std::vector<std::vector<std::uint32_t>*> big;
  for (auto& b : blobs)
    if (static_cast<int>(b.size()) >= p.min_blob_points) big.push_back(&b);
  std::stable_sort(big.begin(), big.end(), [](auto* a, auto* b) { return a->size() > b->size(); });
  if (blobs_found) *blobs_found = big.size();
  if (big.empty())
    throw Error("no colour blob of at least " + std::to_string(p.min_blob_points) +
                " points (seam.min_blob_points): check the marker's colour limits (seam.hue, seam.sat, seam.val) "
                "and seam.clip_distance");
  if (p.blob >= static_cast<int>(big.size()))
    throw Error("seam.blob is " + std::to_string(p.blob) + " but only " + std::to_string(big.size()) +
                " colour blob(s) were found");
  std::vector<std::uint32_t> kept = *big[p.blob];
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace seamline::seam
