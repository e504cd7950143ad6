#include "edges/cloud_scale.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/grid_key.h"
#include "edges/plane_model.h"

namespace seamline::edges {

namespace {

constexpr std::size_t kMaxSamples = 2000;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

// Nearest neighbour, nearest neighbour across its direction, and the rms of a
// plane through the neighbours within `radius` (0: not measured).
struct LocalMeasure {
  double nearest = 0, across = 0, rms = -1;
};

LocalMeasure measure(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& nb, double radius) {
  LocalMeasure m;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  for (const auto& q : nb) {
    const double d = (q - p).norm();
    if (d > 1e-9 && d < best) {
      best = d;
      dir = (q - p) / d;
    }
  }
  if (!std::isfinite(best)) return m;
  m.nearest = best;
  double across = std::numeric_limits<double>::infinity();
  for (const auto& q : nb) {
    const double d = (q - p).norm();
    if (d > 1e-9 && d < across && std::abs((q - p).dot(dir)) < 0.5 * d) across = d;
  }
  m.across = std::isfinite(across) ? across : 0;
  if (radius > 0) {
    Moments mo;
    for (const auto& q : nb)
      if ((q - p).squaredNorm() <= radius * radius) mo.add(q - p);
    mo.add(Eigen::Vector3d::Zero());
    if (mo.n >= 8) {
      const PlaneFit fit = fitPlane(mo, p);
      if (fit.ok) m.rms = fit.rms;
    }
  }
  return m;
}

// The points of `cloud` (among `kept`) in the cells of side `cell` around each
// sample point: one pass over the points, an open-addressing hash of the
// sample's cells (a few thousand), no allocation per point.
class SampleNeighbourhoods {
 public:
  SampleNeighbourhoods(const PointCloud& cloud, const CompactIndices& kept, const std::vector<Eigen::Vector3d>& samples,
                       const Eigen::Vector3d& ref, double cell)
      : ref_(ref), cell_(cell) {
    std::size_t cap = 1;
    while (cap < samples.size() * 27 * 2) cap <<= 1;
    keys_.assign(cap, kEmpty);
    slot_of_.assign(cap, 0);
    for (const auto& s : samples)
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) insert(cellKey(s - ref_, cell_, dx, dy, dz));
    std::vector<std::uint32_t> count(cells_ + 1, 0);
    std::vector<std::int64_t> where(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      where[k] = find(cellKey(cloud.points[kept[k]].cast<double>() - ref_, cell_));
      if (where[k] >= 0) ++count[where[k] + 1];
    }
    for (std::size_t c = 0; c < cells_; ++c) count[c + 1] += count[c];
    start_ = count;
    points_.resize(count.back());
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (where[k] >= 0) points_[count[where[k]]++] = cloud.points[kept[k]].cast<double>();
  }

  // The points in the 27 cells around p.
  void around(const Eigen::Vector3d& p, std::vector<Eigen::Vector3d>& out) const {
    out.clear();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::int64_t c = find(cellKey(p - ref_, cell_, dx, dy, dz));
          if (c < 0) continue;
          out.insert(out.end(), points_.begin() + start_[c], points_.begin() + start_[c + 1]);
        }
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  static std::size_t mix(std::uint64_t k) { return static_cast<std::size_t>(mixCellKey(k)); }
  void insert(std::uint64_t k) {
    const std::size_t mask = keys_.size() - 1;
    for (std::size_t s = mix(k) & mask;; s = (s + 1) & mask) {
      if (keys_[s] == k) return;
      if (keys_[s] == kEmpty) {
        keys_[s] = k;
        slot_of_[s] = static_cast<std::uint32_t>(cells_++);
        return;
      }
    }
  }
  std::int64_t find(std::uint64_t k) const {
    const std::size_t mask = keys_.size() - 1;
    for (std::size_t s = mix(k) & mask;; s = (s + 1) & mask) {
      if (keys_[s] == k) return slot_of_[s];
      if (keys_[s] == kEmpty) return -1;
    }
  }

  Eigen::Vector3d ref_;
  double cell_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> slot_of_;
  std::size_t cells_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<Eigen::Vector3d> points_;
};

// A seeded sample of positions in `kept`: the same cloud gives the same numbers.
std::vector<std::uint32_t> samplePositions(const CompactIndices& kept, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint32_t> pick;
  if (kept.size() <= kMaxSamples) {
    pick = kept.toVector();
  } else {
    std::uniform_int_distribution<std::size_t> any(0, kept.size() - 1);
    pick.resize(kMaxSamples);
    for (auto& p : pick) p = kept[any(rng)];
    std::sort(pick.begin(), pick.end());
  }
  return pick;
}

// The samples' box without the outer 1 % on each axis (s.lo, s.hi).
void robustBox(const std::vector<Eigen::Vector3d>& samples, CloudScale& s) {
  std::vector<double> axis(samples.size());
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < samples.size(); ++i) axis[i] = samples[i][a];
    const std::size_t lo = axis.size() / 100, hi = axis.size() - 1 - axis.size() / 100;
    std::nth_element(axis.begin(), axis.begin() + lo, axis.end());
    s.lo[a] = axis[lo];
    std::nth_element(axis.begin(), axis.begin() + hi, axis.end());
    s.hi[a] = axis[hi];
  }
}

// Every sample measured on its own (on all cores), the results kept in sample
// order so that the medians do not depend on the number of cores.
template <class Neighbours> std::vector<LocalMeasure> measureAll(const std::vector<Eigen::Vector3d>& samples,
                                                                 double radius, const Neighbours& neighbours) {
  const std::size_t count = samples.size();
  std::vector<LocalMeasure> out(count);
#pragma omp parallel
  {
    std::vector<Eigen::Vector3d> nb;
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(count); ++k) {
      neighbours(static_cast<std::size_t>(k), nb);
      out[k] = measure(samples[k], nb, radius);
    }
  }
  return out;
}

// Spacing, line spacing and the local plane rms of an organized cloud (rms).
void measureOrganized(const PointCloud& cloud, const std::vector<std::uint32_t>& pick,
                      const std::vector<Eigen::Vector3d>& samples, CloudScale& s, std::vector<double>& rms) {
  std::vector<double> nearest, across;
  // Image neighbours: a 7 x 7 window holds the nearest samples of a depth
  // image and, at the rows' spacing, those of the next scan lines.
  const int W = static_cast<int>(cloud.width), H = static_cast<int>(cloud.height);
  auto window = [&](std::uint32_t i, std::vector<Eigen::Vector3d>& out) {
    out.clear();
    const int u = static_cast<int>(i % cloud.width), v = static_cast<int>(i / cloud.width);
    for (int dv = -3; dv <= 3; ++dv)
      for (int du = -3; du <= 3; ++du) {
        const int uu = u + du, vv = v + dv;
        if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
        const Eigen::Vector3f& q = cloud.points[static_cast<std::size_t>(vv) * W + uu];
        if (isFinite(q)) out.push_back(q.cast<double>());
      }
  };
  const auto inWindow = [&](std::size_t k, std::vector<Eigen::Vector3d>& out) { window(pick[k], out); };
  const auto m1 = measureAll(samples, 0, inWindow);
  for (const LocalMeasure& m : m1) {
    if (m.nearest > 0) nearest.push_back(m.nearest);
    if (m.across > 0) across.push_back(m.across);
  }
  s.spacing = median(nearest);
  s.line_spacing = across.empty() ? s.spacing : median(across);
  const double radius = 3 * std::max(s.spacing, s.line_spacing);
  const auto m2 = measureAll(samples, radius, inWindow);
  for (const LocalMeasure& m : m2)
    if (m.rms >= 0) rms.push_back(m.rms);
}

// The same for a cloud without an image: neighbours from a hash of cells.
void measureUnorganized(const PointCloud& cloud, const CompactIndices& kept,
                        const std::vector<Eigen::Vector3d>& samples, CloudScale& s, std::vector<double>& rms) {
  std::vector<double> nearest, across;
  // A first cell from the sample's box (a scan is a surface), then one from
  // the measured spacing for the noise neighbourhoods.
  Eigen::Vector3d side = s.hi - s.lo;
  std::sort(side.data(), side.data() + 3);
  const double guess = std::sqrt(side[2] * std::max(side[1], 1e-3 * side[2]) / double(kept.size()));
  const Eigen::Vector3d ref = samples.front();
  double cell = std::max(3 * guess, 1e-4);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const SampleNeighbourhoods hood(cloud, kept, samples, ref, cell);
    nearest.clear();
    across.clear();
    const auto inCells = [&](std::size_t k, std::vector<Eigen::Vector3d>& out) { hood.around(samples[k], out); };
    const auto m1 = measureAll(samples, 0, inCells);
    for (const LocalMeasure& m : m1) {
      if (m.nearest > 0) nearest.push_back(m.nearest);
      if (m.across > 0 && m.across <= cell) across.push_back(m.across);
    }
    // Most samples must find their across-neighbour inside the cells searched.
    if (across.size() * 2 >= samples.size() || attempt == 2) break;
    cell *= 2.5;
  }
  s.spacing = median(nearest);
  s.line_spacing = across.empty() ? s.spacing : median(across);
  const double radius = 3 * std::max(s.spacing, s.line_spacing);
  const SampleNeighbourhoods hood(cloud, kept, samples, ref, radius);
  const auto inCells = [&](std::size_t k, std::vector<Eigen::Vector3d>& out) { hood.around(samples[k], out); };
  const auto m2 = measureAll(samples, radius, inCells);
  for (const LocalMeasure& m : m2)
    if (m.rms >= 0) rms.push_back(m.rms);
}

}  // namespace

CloudScale estimateScale(const PointCloud& cloud, const CompactIndices& kept, std::uint64_t seed) {
  CloudScale s;
  if (kept.size() < 10) return s;
  const std::vector<std::uint32_t> pick = samplePositions(kept, seed);
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(pick.size());
  for (std::uint32_t i : pick) samples.push_back(cloud.points[i].cast<double>());
  s.samples = static_cast<int>(samples.size());
  robustBox(samples, s);
  std::vector<double> rms;
  if (cloud.isOrganized())
    measureOrganized(cloud, pick, samples, s, rms);
  else
    measureUnorganized(cloud, kept, samples, s, rms);
  s.noise = median(rms);
  s.line_scanner = s.line_spacing > 2 * s.spacing;
  return s;
}

DerivedParams deriveParams(const EdgeConfig& c, const CloudScale& s) {
  DerivedParams d;
  // Voxels hold a few samples of each scan line and at least two lines; 5 mm is
  // the floor (the published method's scale: faces of 20 mm and more, Kinect-class
  // noise), so dense sensors keep the grid that the accuracy figures were made with.
  d.voxel_size = c.planes.voxel_size > 0 ? c.planes.voxel_size : std::max(0.005, 2.0 * s.line_spacing);
  // Points within three voxels of a line touch it: a fillet or a rounded edge
  // leaves a gap of about a voxel on either face, and scan lines several mm apart
  // may miss the corner itself.
  d.near_distance = c.adjacency.near_distance > 0 ? c.adjacency.near_distance : 3 * d.voxel_size;
  // As many voxels as cover 200 mm^2 near the line (8 of 5 mm), at least 3.
  d.min_points = c.adjacency.min_points > 0
                     ? c.adjacency.min_points
                     : std::max(3, static_cast<int>(std::lround(200e-6 / (d.voxel_size * d.voxel_size))));
  // A gap of three voxels (or three scan lines) splits a segment.
  d.max_gap = c.lines.max_gap > 0 ? c.lines.max_gap : std::max(3 * d.voxel_size, 3 * s.line_spacing);
  // The shortest seam is a property of the parts, not of the sensor.
  d.min_length = c.lines.min_length;
  return d;
}

EdgeConfig resolvedConfig(const EdgeConfig& config, const CloudScale& scale) {
  const DerivedParams d = deriveParams(config, scale);
  EdgeConfig c = config;
  c.planes.voxel_size = d.voxel_size;
  c.adjacency.near_distance = d.near_distance;
  c.adjacency.min_points = d.min_points;
  c.lines.max_gap = d.max_gap;
  c.lines.min_length = d.min_length;
  return c;
}

}  // namespace seamline::edges
