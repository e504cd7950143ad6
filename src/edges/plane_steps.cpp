#include "edges/plane_steps.h"

#include "edges/plane_model.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace seamline::edges {

namespace {

// The voxels' centroids (relative to the grid's reference) gathered once: the
// passes below then read them in order, not across the grid.
struct Gathered {
  std::vector<Eigen::Vector3d> at;
  Eigen::Vector3d surface_normal = Eigen::Vector3d::UnitZ();
};

// Every `stride`-th voxel's centroid. The surfaces' normal is their mean clear
// neighbourhood normal (signs aligned to `normal`), or `normal` where fewer than
// half of them have one.
Gathered gather(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels, const Eigen::Vector3d& normal,
                std::size_t stride) {
  Gathered g;
  g.at.reserve(voxels.size() / stride + 1);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t clear = 0;
  for (std::size_t i = 0; i < voxels.size(); i += stride) {
    if (i + 16 * stride < voxels.size()) grid.prefetch(voxels[i + 16 * stride]);
    g.at.push_back(grid.centroid(voxels[i]) - grid.reference());
    const Eigen::Vector3d n = grid.neighbourhoodNormal(voxels[i]).cast<double>();
    if (n.isZero()) continue;
    sum += n.dot(normal) < 0 ? Eigen::Vector3d(-n) : n;
    ++clear;
  }
  g.surface_normal = 2 * clear >= g.at.size() && sum.norm() > 0 ? Eigen::Vector3d(sum.normalized()) : normal;
  return g;
}

// The height splitting `heights` into two groups of the largest between-group
// variance (Otsu's rule on a histogram of 256 bins).
double otsuSplit(const std::vector<double>& heights, double lo, double hi) {
  constexpr int kBins = 256;
  std::array<double, kBins> count{}, sum{};
  const double width = (hi - lo) / kBins;
  for (double h : heights) {
    const int b = std::min(kBins - 1, static_cast<int>((h - lo) / width));
    count[b] += 1;
    sum[b] += h;
  }
  const double n = double(heights.size());
  double total = 0;
  for (double s : sum) total += s;
  double n0 = 0, s0 = 0, best = -1, split = 0.5 * (lo + hi);
  for (int b = 0; b + 1 < kBins; ++b) {
    n0 += count[b];
    s0 += sum[b];
    if (n0 == 0 || n0 == n) continue;
    const double m0 = s0 / n0, m1 = (total - s0) / (n - n0);
    const double between = n0 * (n - n0) * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      split = lo + (b + 1) * width;
    }
  }
  return split;
}

// The two height groups along a normal: the split, each group's size, mean and rms.
struct HeightGroups {
  std::vector<double> heights;
  double split = 0;
  std::array<double, 2> count{}, mean{}, rms{};
  double apart() const { return mean[1] - mean[0]; }
};

// False when every height lies within `threshold` of the others (one surface).
bool groupHeights(const Gathered& g, const Eigen::Vector3d& n, double threshold, HeightGroups& out) {
  out.heights.resize(g.at.size());
  for (std::size_t i = 0; i < g.at.size(); ++i) out.heights[i] = n.dot(g.at[i]);
  const auto [lo, hi] = std::minmax_element(out.heights.begin(), out.heights.end());
  if (*hi - *lo < threshold) return false;
  out.split = otsuSplit(out.heights, *lo, *hi);
  std::array<double, 2> sum{}, squares{};
  out.count = {};
  for (double h : out.heights) {
    const int k = h >= out.split;
    out.count[k] += 1;
    sum[k] += h;
    squares[k] += h * h;
  }
  for (int k = 0; k < 2; ++k) {
    out.mean[k] = out.count[k] > 0 ? sum[k] / out.count[k] : 0;
    out.rms[k] = out.count[k] > 0 ? std::sqrt(std::max(0.0, squares[k] / out.count[k] - out.mean[k] * out.mean[k])) : 0;
  }
  return true;
}

// The normal of the plane fitted to the larger group: one surface, where the
// mean neighbourhood normal leans with the step's edge.
Eigen::Vector3d largerGroupsNormal(const Gathered& g, const HeightGroups& h, const Eigen::Vector3d& n) {
  const bool upper = h.count[1] >= h.count[0];  // the side the caller keeps
  Moments m;
  for (std::size_t i = 0; i < g.at.size(); ++i)
    if ((h.heights[i] >= h.split) == upper) {
      m.n += 1;
      m.sum += g.at[i];
      m.outer += g.at[i] * g.at[i].transpose();
    }
  const PlaneFit fit = fitPlane(m, Eigen::Vector3d::Zero());
  if (!fit.ok) return n;
  return fit.plane.normal.dot(n) < 0 ? Eigen::Vector3d(-fit.plane.normal) : fit.plane.normal;
}

// The share of `group` (sorted) in its largest connected piece.
double largestPieceShare(const VoxelGrid& grid, const std::vector<std::uint32_t>& group) {
  std::vector<std::uint8_t> seen(group.size(), 0);
  std::vector<std::uint32_t> queue;
  std::size_t largest = 0;
  auto at = [&](std::uint32_t v) {
    const auto it = std::lower_bound(group.begin(), group.end(), v);
    return it != group.end() && *it == v ? std::size_t(it - group.begin()) : group.size();
  };
  for (std::size_t s = 0; s < group.size(); ++s) {
    if (seen[s]) continue;
    seen[s] = 1;
    queue.assign(1, group[s]);
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (auto nb = grid.neighboursBegin(queue[q]); nb != grid.neighboursEnd(queue[q]); ++nb)
        if (const std::size_t k = at(*nb); k < group.size() && !seen[k]) {
          seen[k] = 1;
          queue.push_back(*nb);
        }
    largest = std::max(largest, queue.size());
  }
  return group.empty() ? 0.0 : double(largest) / double(group.size());
}

}  // namespace

std::vector<std::uint32_t> voxelsAcrossAStep(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels,
                                             const Eigen::Vector3d& normal, const StepSplitParams& params) {
  if (voxels.size() < 2 * params.min_voxels) return {};
  HeightGroups h;
  {
    // One surface (almost every plane) ends here, on a sample of 4096 voxels:
    // along the mean normal, which leans by about a degree at most, a step's
    // groups (two plates' tops, each a good part of the plane) lie well over
    // half the threshold and 3 of their rms apart. Noise (a normal
    // distribution) splits into halves 2.7 of their rms apart.
    const Gathered sample = gather(grid, voxels, normal, std::max<std::size_t>(1, voxels.size() / 4096));
    if (!groupHeights(sample, sample.surface_normal, params.threshold, h) || h.apart() < 0.5 * params.threshold ||
        h.apart() < 0.75 * params.spread_ratio * std::max(h.rms[0], h.rms[1]))
      return {};
  }
  const Gathered g = gather(grid, voxels, normal, 1);
  if (!groupHeights(g, g.surface_normal, params.threshold, h)) return {};
  if (!groupHeights(g, largerGroupsNormal(g, h, g.surface_normal), params.threshold, h)) return {};
  if (std::min(h.count[0], h.count[1]) < double(params.min_voxels)) return {};
  if (h.apart() < params.threshold || h.apart() < params.spread_ratio * std::max(h.rms[0], h.rms[1])) return {};
  // Two surfaces side by side, each in one piece: not the interleaved bands of
  // a scanner's rings, nor scattered stray voxels.
  std::array<std::vector<std::uint32_t>, 2> groups;
  for (std::size_t i = 0; i < voxels.size(); ++i) groups[h.heights[i] >= h.split].push_back(voxels[i]);
  for (auto& group : groups) {
    std::sort(group.begin(), group.end());
    if (largestPieceShare(grid, group) < params.min_piece_share) return {};
  }
  return std::move(groups[h.count[1] < h.count[0]]);
}

}  // namespace seamline::edges
