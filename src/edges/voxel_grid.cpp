#include "edges/voxel_grid.h"

#include <cmath>
#include <cstdint>

namespace seamline::edges {

namespace {
constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
constexpr int kBias = 1 << 20;  // 21 bits per axis: +-1M voxels
inline std::uint64_t mix(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  return k;
}
}  // namespace

std::uint64_t VoxelGrid::key(int ix, int iy, int iz) {
  return (std::uint64_t(ix + kBias) << 42) | (std::uint64_t(iy + kBias) << 21) | std::uint64_t(iz + kBias);
}

std::int64_t VoxelGrid::lookup(std::uint64_t k) const {
  if (slot_keys_.empty()) return -1;
  for (std::size_t s = mix(k) & mask_;; s = (s + 1) & mask_) {
    if (slot_keys_[s] == k) return slot_values_[s];
    if (slot_keys_[s] == kEmpty) return -1;
  }
}

void VoxelGrid::grow() {
  const std::size_t cap = slot_keys_.empty() ? 1 << 14 : slot_keys_.size() * 2;
  std::vector<std::uint64_t> keys(cap, kEmpty);
  std::vector<std::uint32_t> values(cap);
  const std::size_t mask = cap - 1;
  for (std::size_t i = 0; i < slot_keys_.size(); ++i) {
    if (slot_keys_[i] == kEmpty) continue;
    std::size_t s = mix(slot_keys_[i]) & mask;
    while (keys[s] != kEmpty) s = (s + 1) & mask;
    keys[s] = slot_keys_[i];
    values[s] = slot_values_[i];
  }
  slot_keys_.swap(keys);
  slot_values_.swap(values);
  mask_ = mask;
}

std::uint32_t VoxelGrid::insert(std::uint64_t k, const std::array<int, 3>& cell) {
  if ((centroids_.size() + 1) * 2 > slot_keys_.size()) grow();
  std::size_t s = mix(k) & mask_;
  while (true) {
    if (slot_keys_[s] == k) return slot_values_[s];
    if (slot_keys_[s] == kEmpty) break;
    s = (s + 1) & mask_;
  }
  const auto v = static_cast<std::uint32_t>(centroids_.size());
  slot_keys_[s] = k;
  slot_values_[s] = v;
  centroids_.emplace_back(Eigen::Vector3d::Zero());
  moments_.emplace_back();
  cells_.push_back(cell);
  return v;
}

VoxelGrid::VoxelGrid(const PointCloud& cloud, const std::vector<std::uint32_t>& indices, double voxel_size)
    : voxel_size_(voxel_size) {
  if (indices.empty()) return;
  reference_ = cloud.points[indices.front()].cast<double>();
  const double inv = 1.0 / voxel_size;
  point_voxel_.resize(indices.size());
  // Surfaces fill a few points per voxel; reserving avoids most regrowth.
  const std::size_t expected = indices.size() / 4 + 1024;
  centroids_.reserve(expected);
  moments_.reserve(expected);
  cells_.reserve(expected);
  std::uint64_t lastKey = kEmpty;
  std::uint32_t lastVoxel = 0;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Eigen::Vector3d rel = cloud.points[indices[k]].cast<double>() - reference_;
    const std::array<int, 3> c{static_cast<int>(std::floor(rel.x() * inv)), static_cast<int>(std::floor(rel.y() * inv)),
                               static_cast<int>(std::floor(rel.z() * inv))};
    const std::uint64_t kk = key(c[0], c[1], c[2]);
    // Neighbouring pixels usually share a voxel: skip the hash for them.
    const std::uint32_t v = kk == lastKey ? lastVoxel : insert(kk, c);
    lastKey = kk;
    lastVoxel = v;
    point_voxel_[k] = v;
    moments_[v].add(rel);
  }
  for (std::size_t v = 0; v < centroids_.size(); ++v)
    centroids_[v] = reference_ + moments_[v].sum / moments_[v].n;
  buildAdjacency();
}

void VoxelGrid::buildAdjacency() {
  adjacency_.clear();
  adjacency_.reserve(size() * 12);
  adjacency_start_.assign(1, 0);
  adjacency_start_.reserve(size() + 1);
  for (std::uint32_t v = 0; v < size(); ++v) {
    const auto& c = cells_[v];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (!dx && !dy && !dz) continue;
          const std::int64_t n = find(c[0] + dx, c[1] + dy, c[2] + dz);
          if (n >= 0) adjacency_.push_back(static_cast<std::uint32_t>(n));
        }
    adjacency_start_.push_back(static_cast<std::uint32_t>(adjacency_.size()));
  }
}

std::int64_t VoxelGrid::find(int ix, int iy, int iz) const { return lookup(key(ix, iy, iz)); }


std::vector<Eigen::Vector3f> VoxelGrid::neighbourhoodNormals() const {
  std::vector<Eigen::Vector3f> normals(size(), Eigen::Vector3f::Zero());
#pragma omp parallel for schedule(static)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(size()); ++v) {
    Moments m = moments_[v];
    for (auto it = neighboursBegin(v); it != neighboursEnd(v); ++it) m.add(moments_[*it]);
    const PlaneFit fit = fitPlane(m, reference_, /*fast=*/true);
    // 0.06: a patch whose noise is under a fifth of its extent.
    if (fit.ok && fit.variation < 0.06) normals[v] = fit.plane.normal.cast<float>();
  }
  return normals;
}

}  // namespace seamline::edges
