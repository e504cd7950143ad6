#include "sim/sensor_artefacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seamline::sim {

namespace {
constexpr double kKinectFocalPx = 580.0, kKinectBaseline = 0.075, kSubpixel = 1.0 / 8.0;
constexpr double kCutoffDeg = 81.0;  // incidence beyond which nothing returns (simulator.cpp)
}  // namespace

double kinectDisparityStep(double z) { return z * z * kSubpixel / (kKinectFocalPx * kKinectBaseline); }

double quantiseKinectDepth(double z) {
  if (!(z > 0)) return z;
  const double fb = kKinectFocalPx * kKinectBaseline;
  const double steps = std::round(fb / z / kSubpixel);
  return steps > 0 ? fb / (steps * kSubpixel) : z;
}

void smearDepthByWindow(std::vector<double>& depth, int W, int H, int window) {
  if (window < 2) return;
  const int r = window / 2;
  // Summed-area tables of the disparity and of the count of valid pixels.
  const std::size_t stride = static_cast<std::size_t>(W) + 1;
  std::vector<double> sum(stride * (H + 1), 0.0), cnt(stride * (H + 1), 0.0);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double z = depth[static_cast<std::size_t>(v) * W + u];
      const bool ok = std::isfinite(z) && z > 0;
      const std::size_t i = (v + 1) * stride + (u + 1);
      sum[i] = (ok ? 1.0 / z : 0.0) + sum[i - 1] + sum[i - stride] - sum[i - stride - 1];
      cnt[i] = (ok ? 1.0 : 0.0) + cnt[i - 1] + cnt[i - stride] - cnt[i - stride - 1];
    }
  auto box = [&](const std::vector<double>& t, int u0, int v0, int u1, int v1) {
    return t[v1 * stride + u1] - t[v0 * stride + u1] - t[v1 * stride + u0] + t[v0 * stride + u0];
  };
  std::vector<double> out = depth;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      if (!std::isfinite(depth[i])) continue;
      const int u0 = std::max(0, u - r), v0 = std::max(0, v - r), u1 = std::min(W, u + r + 1),
                v1 = std::min(H, v + r + 1);
      const double n = box(cnt, u0, v0, u1, v1);
      // A window cut by the image border is not symmetric: a plane's mean disparity
      // there is not the centre's; keep the centre (the border is background anyway).
      if (u0 != u - r || v0 != v - r || u1 != u + r + 1 || v1 != v + r + 1) continue;
      if (n > 0) out[i] = n / box(sum, u0, v0, u1, v1);
    }
  depth.swap(out);
}

double dropoutChance(const SimParams& p, double cosi, bool metal) {
  double chance = 0;
  if (metal && p.specular_cone_deg > 0 && cosi >= std::cos(p.specular_cone_deg * M_PI / 180.0))
    chance = p.specular_dropout;
  if (p.grazing_holes_deg > 0) {
    const double incidence = std::acos(std::clamp(cosi, 0.0, 1.0)) * 180.0 / M_PI;
    if (incidence > p.grazing_holes_deg)
      chance = std::max(
          chance, std::min(1.0, (incidence - p.grazing_holes_deg) / std::max(1e-9, kCutoffDeg - p.grazing_holes_deg)));
  }
  return chance;
}

}  // namespace seamline::sim
