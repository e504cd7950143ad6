#include "edges/voxel_grid.h"

#include <algorithm>
#include <cmath>

#include <omp.h>
#include <cstdint>

#include "core/grid_key.h"
#include "edges/voxel_numbering.h"

namespace seamline::edges {

std::uint64_t VoxelGrid::key(int ix, int iy, int iz) {
  return packCellKey(std::uint64_t(ix + kCellKeyBias), std::uint64_t(iy + kCellKeyBias),
                     std::uint64_t(iz + kCellKeyBias));
}

VoxelGrid::VoxelGrid(const PointCloud& cloud, const CompactIndices& indices, double voxel_size,
                     const Progress* progress, const std::vector<std::uint32_t>* view_begins)
    : voxel_size_(voxel_size) {
  if (indices.empty()) return;
  reference_ = cloud.points[indices.front()].cast<double>();
  VoxelNumbering numbering = numberVoxels(cloud, indices, reference_, voxel_size, view_begins, progress);
  cells_.resize(numbering.keys.size());
  for (std::size_t v = 0; v < cells_.size(); ++v)
    for (int axis = 0; axis < 3; ++axis)
      cells_[v][axis] = static_cast<int>(cellKeyField(numbering.keys[v], axis)) - kCellKeyBias;
  // The grid is kept for re-runs: no spare capacity (the lists grew by doubling).
  views_ = std::move(numbering.views);
  views_.shrink_to_fit();
  point_voxel_ = CompactIndices::fromValues(std::move(numbering.point_voxel));  // frees the plain list
  sumMoments(cloud, indices, progress);
  buildAdjacency(numbering.keys);
  computeNormals();
}

// Each voxel's point moments, relative to its corner, and its centroid.
void VoxelGrid::sumMoments(const PointCloud& cloud, const CompactIndices& indices, const Progress* progress) {
  const std::size_t n = indices.size();
  moments_.assign(cells_.size(), LocalMoments{});
  // Each thread sums the voxels of its own range of numbers: no two write one
  // voxel, and each voxel's sum runs in point order on any number of cores.
  // (A range, not v % threads: that division per point was a fifth of the stage.)
#pragma omp parallel
  {
    const std::uint64_t threads = static_cast<std::uint64_t>(omp_get_num_threads());
    const std::uint64_t me = static_cast<std::uint64_t>(omp_get_thread_num());
    // Voxels are numbered in point order, so the voxel of the point at a
    // fraction of the list splits the points about evenly (an even split of
    // the numbers left one thread twice the points of the other).
    // (A running maximum: the ranges must not overlap.)
    auto split = [&](std::uint64_t t) {
      std::uint32_t at = 0;
      for (std::uint64_t s = 1; s <= t; ++s)
        at = std::max(at, s == threads ? static_cast<std::uint32_t>(cells_.size()) : point_voxel_[n * s / threads]);
      return at;
    };
    const std::uint32_t lo = split(me), hi = split(me + 1);
    // A block of the two lists at a time, decoded in loops of their own.
    constexpr std::size_t kBlock = 2048;
    std::uint32_t voxel[kBlock], index[kBlock];
    for (std::size_t b0 = 0; b0 < n; b0 += kBlock) {
      if ((b0 & 0xfffff) < kBlock && progress && progress->isCancelled()) break;  // thrown below
      const std::size_t count = std::min(kBlock, n - b0);
      point_voxel_.decode(b0, count, voxel);
      indices.decode(b0, count, index);
      for (std::size_t j = 0; j < count; ++j) {
        const std::uint32_t v = voxel[j];
        if (v < lo || v >= hi) continue;
        const auto& c = cells_[v];
        const Eigen::Vector3d rel = cloud.points[index[j]].cast<double>() - reference_;
        const float x = static_cast<float>(rel.x() - c[0] * voxel_size_);
        const float y = static_cast<float>(rel.y() - c[1] * voxel_size_);
        const float z = static_cast<float>(rel.z() - c[2] * voxel_size_);
        LocalMoments& m = moments_[v];
        m.n += 1;
        m.sx += x;
        m.sy += y;
        m.sz += z;
        m.xx += x * x;
        m.xy += x * y;
        m.xz += x * z;
        m.yy += y * y;
        m.yz += y * z;
        m.zz += z * z;
      }
    }
  }
  checkCancelled(progress);
  centroids_.resize(cells_.size());
  for (std::size_t v = 0; v < centroids_.size(); ++v) {
    const auto& m = moments_[v];
    const auto& c = cells_[v];
    centroids_[v] =
        reference_ + voxel_size_ * Eigen::Vector3d(c[0], c[1], c[2]) + Eigen::Vector3d(m.sx, m.sy, m.sz) / m.n;
  }
}

Moments VoxelGrid::moments(std::uint32_t v) const {
  const auto& m = moments_[v];
  const auto& c = cells_[v];
  const Eigen::Vector3d o = voxel_size_ * Eigen::Vector3d(c[0], c[1], c[2]);
  const Eigen::Vector3d s(m.sx, m.sy, m.sz);
  Eigen::Matrix3d S;
  S << m.xx, m.xy, m.xz, m.xy, m.yy, m.yz, m.xz, m.yz, m.zz;
  // Shift from the cell corner to the grid's reference point.
  Moments out;
  out.n = m.n;
  out.sum = s + m.n * o;
  out.outer = S + o * s.transpose() + s * o.transpose() + m.n * o * o.transpose();
  return out;
}

namespace {

struct SortedCell {
  std::uint64_t key;
  std::uint32_t voxel;
};

// Sorts by key, least significant byte first, skipping the bytes all keys share
// (a scene spans a few hundred cells an axis: five or six of the eight vary).
void radixSortCells(SortedCell* first, SortedCell* last, std::vector<SortedCell>& tmp) {
  const std::size_t n = static_cast<std::size_t>(last - first);
  if (n < 2) return;
  std::uint64_t varying = 0;
  for (const SortedCell* c = first; c != last; ++c) varying |= c->key ^ first->key;
  tmp.resize(n);
  SortedCell *from = first, *to = tmp.data();
  for (int shift = 0; shift < 64; shift += 8) {
    if (((varying >> shift) & 0xff) == 0) continue;
    std::array<std::size_t, 257> at{};
    for (std::size_t i = 0; i < n; ++i) ++at[((from[i].key >> shift) & 0xff) + 1];
    for (int b = 0; b < 256; ++b) at[b + 1] += at[b];
    for (std::size_t i = 0; i < n; ++i) to[at[(from[i].key >> shift) & 0xff]++] = from[i];
    std::swap(from, to);
  }
  if (from != first) std::copy(from, from + n, first);
}

using ForwardList = std::array<std::uint32_t, 13>;

// The forward neighbours of each cell of `s` (one capture's cells, sorted by
// key), in the order of the offsets (dx, dy, dz) read as a number: the order
// the 13 hash probes gave, so that every later stage visits them alike.
// `offset` turns a cell's key into the key of the cell (x+dx, y+dy, z-1) of
// each forward column, of (x, y, z+1) for the cell's own.
constexpr int kColumns = 5;
void sweepForward(const SortedCell* s, std::size_t n, const std::array<std::uint64_t, kColumns>& offset,
                  std::vector<ForwardList>& forward, std::vector<std::uint8_t>& forwardCount) {
  const SortedCell* end = s + n;
#pragma omp parallel
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t me = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t lo = n * me / threads, hi = n * (me + 1) / threads;
    const SortedCell* cursor[kColumns];
    for (int c = 0; c < kColumns && lo < hi; ++c)
      cursor[c] = std::lower_bound(s, end, s[lo].key + offset[c],
                                   [](const SortedCell& a, std::uint64_t k) { return a.key < k; });
    for (std::size_t i = lo; i < hi; ++i) {
      ForwardList& out = forward[s[i].voxel];
      std::uint8_t count = 0;
      for (int c = 0; c < kColumns; ++c) {
        const std::uint64_t target = s[i].key + offset[c];
        const SortedCell* p = cursor[c];
        while (p != end && p->key < target) ++p;
        cursor[c] = p;
        for (std::uint64_t dz = 0; dz < (c == 0 ? 1u : 3u); ++dz)
          if (p != end && p->key == target + dz) out[count++] = (p++)->voxel;
      }
      forwardCount[s[i].voxel] = count;
    }
  }
}

}  // namespace

void VoxelGrid::buildAdjacency(const std::vector<std::uint64_t>& keys) {
  // Adjacency is symmetric: find the 13 forward neighbours and mirror them.
  // They are found by a sweep over the cells in key order (x, then y, then z),
  // not by 13 probes of the hash: the cells of column (x+dx, y+dy) just above
  // z-1 follow the cell's own position in that order, so five cursors, one a
  // column, only move forward, and every read is sequential (the probes went
  // to random places of a table larger than the cache: a third of the stage).
  // A capture's voxels are one range of numbers (numbered in point order), and
  // voxels of different captures are never neighbours: each range is swept alone.
  const std::int64_t M = static_cast<std::int64_t>(size());
  std::vector<ForwardList> forward(size());
  std::vector<std::uint8_t> forwardCount(size(), 0);
  std::vector<SortedCell> sorted(size()), tmp;
  for (std::int64_t v = 0; v < M; ++v) sorted[v] = {keys[v], static_cast<std::uint32_t>(v)};
  // A key plus an offset is the key of the shifted cell: the fields are biased
  // and stay in range (checkCellRange), so no field carries into the next.
  const std::uint64_t origin = key(0, 0, 0);
  const std::array<std::uint64_t, kColumns> offset = {key(0, 0, 1) - origin, key(0, 1, -1) - origin,
                                                      key(1, -1, -1) - origin, key(1, 0, -1) - origin,
                                                      key(1, 1, -1) - origin};
  for (std::size_t begin = 0, end = 0; begin < sorted.size(); begin = end) {
    end = begin + 1;
    while (end < sorted.size() && view(sorted[end].voxel) == view(sorted[begin].voxel)) ++end;
    radixSortCells(sorted.data() + begin, sorted.data() + end, tmp);
    sweepForward(sorted.data() + begin, end - begin, offset, forward, forwardCount);
  }
  std::vector<std::uint32_t> count(size() + 1, 0);
  for (std::int64_t v = 0; v < M; ++v) {
    count[v] += forwardCount[v];
    for (std::uint8_t k = 0; k < forwardCount[v]; ++k) ++count[forward[v][k]];
  }
  adjacency_start_.assign(size() + 1, 0);
  for (std::int64_t v = 0; v < M; ++v) adjacency_start_[v + 1] = adjacency_start_[v] + count[v];
  adjacency_.resize(adjacency_start_.back());
  std::vector<std::uint32_t> at(adjacency_start_.begin(), adjacency_start_.end() - 1);
  for (std::int64_t v = 0; v < M; ++v)
    for (std::uint8_t k = 0; k < forwardCount[v]; ++k) {
      const std::uint32_t nb = forward[v][k];
      adjacency_[at[v]++] = nb;
      adjacency_[at[nb]++] = static_cast<std::uint32_t>(v);
    }
}

std::size_t VoxelGrid::memoryBytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(centroids_) + bytes(moments_) + bytes(cells_) + bytes(views_) + point_voxel_.memoryBytes() +
         bytes(adjacency_) + bytes(adjacency_start_) + bytes(normals_);
}

void VoxelGrid::computeNormals() {
  // 0.10: a patch whose noise is well under a third of its extent. The Kinect
  // at 0.9 m gives about 0.07 on a flat face; edges, corners and flying pixels
  // give 0.15 to 0.33, and so does noise thicker than the neighbourhood, which
  // then leaves most voxels unclear and the caller drops the normal test.
  constexpr double kFlat = 0.10;
  const std::int64_t M = static_cast<std::int64_t>(size());
  // Each voxel's moments are shifted to the reference once, not once for each
  // of the up to 27 neighbourhoods it is part of, and kept as the ten numbers
  // the fit reads (the solver reads the lower triangle only): the neighbourhood
  // sums below are bound by reading them.
  struct Shifted {
    double n, sx, sy, sz, xx, yx, zx, yy, zy, zz;
  };
  std::vector<Shifted> shifted(size());
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < M; ++v) {
    const Moments m = moments(static_cast<std::uint32_t>(v));
    const Eigen::Matrix3d& o = m.outer;
    shifted[v] = {m.n, m.sum.x(), m.sum.y(), m.sum.z(), o(0, 0), o(1, 0), o(2, 0), o(1, 1), o(2, 1), o(2, 2)};
  }
  normals_.resize(size());
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < M; ++v) {
    Shifted s = shifted[v];
    for (auto it = neighboursBegin(static_cast<std::uint32_t>(v)); it != neighboursEnd(static_cast<std::uint32_t>(v));
         ++it) {
      const Shifted& t = shifted[*it];
      s.n += t.n;
      s.sx += t.sx, s.sy += t.sy, s.sz += t.sz;
      s.xx += t.xx, s.yx += t.yx, s.zx += t.zx, s.yy += t.yy, s.zy += t.zy, s.zz += t.zz;
    }
    Moments m;
    m.n = s.n;
    m.sum = Eigen::Vector3d(s.sx, s.sy, s.sz);
    m.outer << s.xx, s.yx, s.zx, s.yx, s.yy, s.zy, s.zx, s.zy, s.zz;
    const PlaneFit fit = fitPlane(m, reference_, /*fast=*/true);
    normals_[v] =
        fit.ok && fit.variation <= kFlat ? Eigen::Vector3f(fit.plane.normal.cast<float>()) : Eigen::Vector3f::Zero();
  }
}

}  // namespace seamline::edges
