#include "edges/point_assignment.h"

#include <algorithm>
#include <array>
#include <limits>

#include <omp.h>

namespace seamline::edges {

namespace {

using Cand = std::array<std::int16_t, 4>;

// Voxels no plane may take (weld metal, root radii): no candidates, and a mark
// that keeps the neighbours' from growing into them. Empty when there are none.
std::vector<std::uint8_t> blockVoxels(std::vector<Cand>& cand, const std::vector<std::uint32_t>* blocked) {
  std::vector<std::uint8_t> isBlocked;
  if (!blocked || blocked->empty()) return isBlocked;
  isBlocked.assign(cand.size(), 0);
  for (std::uint32_t v : *blocked) {
    isBlocked[v] = 1;
    cand[v] = Cand{-1, -1, -1, -1};
  }
  return isBlocked;
}

// Candidate planes per voxel: its own and its neighbours' (up to four), the
// neighbours read backwards. Each voxel's list depends only on the labels.
std::vector<Cand> candidatePlanes(const VoxelGrid& grid, const std::vector<Plane>& planes) {
  const std::size_t M = grid.size();
  const int P = static_cast<int>(planes.size());
  std::vector<std::int16_t> label(M, -1);
  for (int k = 0; k < P; ++k)
    for (std::uint32_t v : planes[k].voxels) label[v] = static_cast<std::int16_t>(k);
  std::vector<Cand> cand(M);
  const std::int64_t voxels = static_cast<std::int64_t>(M);
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < voxels; ++v) {
    Cand c{-1, -1, -1, -1};
    int n = 0;
    const auto vv = static_cast<std::uint32_t>(v);
    const auto take = [&](std::int16_t l) {
      if (l >= 0 && std::find(c.begin(), c.begin() + n, l) == c.begin() + n) c[n++] = l;
    };
    take(label[vv]);
    for (const std::uint32_t* it = grid.neighboursEnd(vv); it != grid.neighboursBegin(vv) && n < 4;) take(label[*--it]);
    cand[vv] = c;
  }
  return cand;
}

// Voxels on edges and corners often have no clear normal, so no plane took
// them or their neighbours; up to three more rings of neighbours give their
// points candidates, or a seam would stop short of a corner or a part's end.
void growCandidates(const VoxelGrid& grid, std::vector<Cand>& cand, const std::vector<std::uint8_t>& isBlocked) {
  const std::size_t M = grid.size();
  for (int ring = 0; ring < 3; ++ring) {
    const std::vector<Cand> previous = cand;
    bool grew = false;
    for (std::uint32_t v = 0; v < M; ++v) {
      if (cand[v][0] >= 0 || (!isBlocked.empty() && isBlocked[v])) continue;
      int n = 0;
      for (auto it = grid.neighboursBegin(v); it != grid.neighboursEnd(v) && n < 4; ++it)
        for (std::int16_t l : previous[*it]) {
          if (l < 0 || n >= 4) break;
          if (std::find(cand[v].begin(), cand[v].begin() + n, l) == cand[v].begin() + n) cand[v][n++] = l;
        }
      grew = grew || n > 0;
    }
    if (!grew) break;
  }
}

// The nearest of the candidate planes within the threshold, or -1.
std::int16_t nearestPlane(const Cand& c, const std::vector<Plane>& planes, const Eigen::Vector3d& p, double threshold) {
  double best = threshold;
  std::int16_t bestPlane = -1;
  for (std::int16_t l : c) {
    if (l < 0) break;
    const double d = std::abs(planes[l].model.signedDistance(p));
    if (d < best) {
      best = d;
      bestPlane = l;
    }
  }
  return bestPlane;
}

// A point's moments, the outer product's six distinct entries only: the same
// sums, bit for bit, as Moments::add (x * y is y * x; the build contracts no
// multiply-adds), for two thirds of the work.
struct PointSums {
  double n = 0, sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  void add(const Eigen::Vector3d& p) {
    n += 1;
    sx += p.x(), sy += p.y(), sz += p.z();
    xx += p.x() * p.x(), xy += p.x() * p.y(), xz += p.x() * p.z();
    yy += p.y() * p.y(), yz += p.y() * p.z(), zz += p.z() * p.z();
  }
  Moments moments() const {
    Moments m;
    m.n = n;
    m.sum = Eigen::Vector3d(sx, sy, sz);
    m.outer << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return m;
  }
};

// The points of one thread under `schedule(static)` (libgomp's split: the
// first n % threads threads one more): the per-thread sums, and so the
// results, stay those of the loop this replaced.
struct PointRange {
  std::size_t begin, end;
};
PointRange staticRange(std::size_t n, int threads, int me) {
  const std::size_t t = static_cast<std::size_t>(threads), i = static_cast<std::size_t>(me);
  const std::size_t q = n / t, r = n % t;
  const std::size_t begin = q * i + std::min(i, r);
  return {begin, begin + q + (i < r ? 1 : 0)};
}

// Entries past the end of each thread's own sums and counts, written for
// every point: with a cache line of them unused, no two threads' writes share
// a line (their allocations lie side by side in the heap).
template <typename T> constexpr std::size_t kPad = 64 / sizeof(T) + 1;

// The lists are read a block at a time, decoded in loops of their own.
constexpr std::size_t kDecodeBlock = 2048;

// A point's plane: one byte a point when there are fewer than 255 planes (the
// usual case: 10 MB instead of 20 at 10 M points), two bytes otherwise.
template <typename Label> constexpr Label kNoPlane = std::numeric_limits<Label>::max();

// Each point to its nearest candidate plane (pointLabel), the planes refit on
// their points `refits` times; the last pass only measures rms and centroid.
template <typename Label> void labelAndRefit(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                                             const std::vector<Cand>& cand, std::vector<Plane>& planes,
                                             double threshold, int refits, const Progress* progress, int threads,
                                             std::vector<Label>& pointLabel) {
  const int P = static_cast<int>(planes.size());
  const auto& pointVoxel = grid.pointVoxel();
  const Eigen::Vector3d ref = grid.reference();
  for (int pass = 0; pass <= refits; ++pass) {
    // Per-thread sums, added in thread order so a run repeats exactly.
    std::vector<std::vector<PointSums>> local(threads, std::vector<PointSums>(P + kPad<PointSums>));
#pragma omp parallel num_threads(threads)
    {
      auto& mine = local[omp_get_thread_num()];
      const PointRange range = staticRange(kept.size(), omp_get_num_threads(), omp_get_thread_num());
      std::uint32_t index[kDecodeBlock], voxel[kDecodeBlock];
      for (std::size_t b0 = range.begin; b0 < range.end; b0 += kDecodeBlock) {
        if (progress && progress->isCancelled()) break;  // thrown below
        const std::size_t count = std::min(kDecodeBlock, range.end - b0);
        kept.decode(b0, count, index);
        pointVoxel.decode(b0, count, voxel);
        for (std::size_t j = 0; j < count; ++j) {
          const Eigen::Vector3d p = cloud.points[index[j]].cast<double>();
          const std::int16_t bestPlane = nearestPlane(cand[voxel[j]], planes, p, threshold);
          pointLabel[b0 + j] = bestPlane >= 0 ? static_cast<Label>(bestPlane) : kNoPlane<Label>;
          if (bestPlane >= 0) mine[bestPlane].add(p - ref);
        }
      }
    }
    checkCancelled(progress);
    std::vector<Moments> sums(P);
    for (const auto& t : local)
      for (int k = 0; k < P; ++k) sums[k].add(t[k].moments());
    for (int k = 0; k < P; ++k) {
      const PlaneFit fit = fitPlane(sums[k], ref);
      if (!fit.ok) continue;
      const bool flip = fit.plane.normal.dot(planes[k].model.normal) < 0;
      if (pass < refits) {
        planes[k].model = fit.plane;
        if (flip) planes[k].model.flip();
      }
      planes[k].rms = fit.rms;
      planes[k].centroid = fit.centroid;
    }
  }
}

// Each block of points is counted and bounded on its own (whichever thread
// takes it); the blocks are then written in order, so every plane's inliers
// stay in point order. Also sets each plane's bounding box.
template <typename Label> void writeInliers(const PointCloud& cloud, const CompactIndices& kept,
                                            const std::vector<Label>& pointLabel, std::vector<Plane>& planes,
                                            int threads) {
  const int P = static_cast<int>(planes.size());
  const std::size_t n = kept.size();
  std::vector<std::vector<std::size_t>> count(threads, std::vector<std::size_t>(P + kPad<std::size_t>, 0));
  std::vector<std::vector<Eigen::Vector3d>> lo(threads), hi(threads);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int me = 0; me < threads; ++me) {
    const std::size_t b0 = n * me / threads, b1 = n * (me + 1) / threads;
    auto& cnt = count[me];
    std::vector<Eigen::Vector3d> mn(P + kPad<Eigen::Vector3d>,
                                    Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()));
    std::vector<Eigen::Vector3d> mx(mn.size(), -mn.front());
    kept.forEach(b0, b1, [&](std::size_t k, std::uint32_t index) {
      const Label l = pointLabel[k];
      if (l == kNoPlane<Label>) return;
      ++cnt[l];
      const Eigen::Vector3d q = cloud.points[index].cast<double>();
      mn[l] = mn[l].cwiseMin(q);
      mx[l] = mx[l].cwiseMax(q);
    });
    lo[me] = std::move(mn);
    hi[me] = std::move(mx);
  }
  std::vector<std::vector<std::size_t>> offset(threads, std::vector<std::size_t>(P + kPad<std::size_t>, 0));
  for (int k = 0; k < P; ++k) {
    Plane& p = planes[k];
    p.min = lo[0][k];
    p.max = hi[0][k];
    std::size_t total = 0;
    for (int t = 0; t < threads; ++t) {
      offset[t][k] = total;
      total += count[t][k];
      p.min = p.min.cwiseMin(lo[t][k]);
      p.max = p.max.cwiseMax(hi[t][k]);
    }
    p.inliers.resize(total);  // every element is written below
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int me = 0; me < threads; ++me) {
    const std::size_t b0 = n * me / threads, b1 = n * (me + 1) / threads;
    auto& at = offset[me];
    kept.forEach(b0, b1, [&](std::size_t k, std::uint32_t index) {
      const Label l = pointLabel[k];
      if (l != kNoPlane<Label>) planes[l].inliers[at[l]++] = index;
    });
  }
}

}  // namespace

void assignPoints(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                  std::vector<Plane>& planes, double threshold, int refits, const Progress* progress,
                  const std::vector<std::uint32_t>* blocked) {
  const int P = static_cast<int>(planes.size());
  if (P == 0) return;
  std::vector<Cand> cand = candidatePlanes(grid, planes);
  const std::vector<std::uint8_t> isBlocked = blockVoxels(cand, blocked);
  growCandidates(grid, cand, isBlocked);
  const int threads = omp_get_max_threads();
  const auto labelAndWrite = [&](auto none) {
    std::vector<decltype(none)> pointLabel(kept.size(), none);
    labelAndRefit(cloud, kept, grid, cand, planes, threshold, refits, progress, threads, pointLabel);
    writeInliers(cloud, kept, pointLabel, planes, threads);
  };
  if (P < kNoPlane<std::uint8_t>)
    labelAndWrite(kNoPlane<std::uint8_t>);
  else
    labelAndWrite(kNoPlane<std::uint16_t>);
  planes.erase(std::remove_if(planes.begin(), planes.end(), [](const Plane& p) { return p.inliers.size() < 10; }),
               planes.end());
}

}  // namespace seamline::edges