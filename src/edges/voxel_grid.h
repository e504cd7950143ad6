#pragma once
// A sparse voxel grid over the selected points of a cloud: per voxel the count,
// the centroid and the moments, plus each point's voxel. Plane hypotheses are
// scored on voxels; full resolution is used only where it matters.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "core/types.h"
#include "edges/compact_indices.h"
#include "edges/plane_model.h"

namespace seamline::edges {

class VoxelGrid {
 public:
  VoxelGrid() = default;
  // `indices` selects the points of `cloud` to use (all finite), all within
  // 2^20 - 2 voxels of the first of them: checkCellRange first.
  // Polls `progress` (may be null) for a cancel: 10 M points take seconds.
  // With `view_begins` (the first cloud index of each capture, ascending, as
  // PointCloud::views) and more than one capture, each capture's points get
  // voxels of their own: a voxel's points were all seen from one sensor, so the
  // two faces of a thin plate seen from its two sides never share one.
  VoxelGrid(const PointCloud& cloud, const CompactIndices& indices, double voxel_size,
            const Progress* progress = nullptr, const std::vector<std::uint32_t>* view_begins = nullptr);

  std::size_t size() const { return centroids_.size(); }
  double voxelSize() const { return voxel_size_; }
  const Eigen::Vector3d& centroid(std::uint32_t v) const { return centroids_[v]; }
  // The mean of these voxels' centroids (zero for none).
  Eigen::Vector3d meanCentroid(const std::vector<std::uint32_t>& voxels) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::uint32_t v : voxels) sum += centroids_[v];
    return voxels.empty() ? sum : Eigen::Vector3d(sum / double(voxels.size()));
  }
  // The voxel's moments relative to reference() (its points' count, sum, outer products).
  Moments moments(std::uint32_t v) const;
  double count(std::uint32_t v) const { return moments_[v].n; }
  // Asks for v's centroid and count ahead of use: loops that visit voxels in
  // search order (not memory order) otherwise wait on every one of them.
  void prefetch(std::uint32_t v) const {
    __builtin_prefetch(&centroids_[v]);
    __builtin_prefetch(&moments_[v]);
  }
  const Eigen::Vector3d& reference() const { return reference_; }
  const std::array<int, 3>& cell(std::uint32_t v) const { return cells_[v]; }
  // The capture whose points the voxel holds (0 when the grid is not split by capture).
  std::uint32_t view(std::uint32_t v) const { return views_.empty() ? 0u : views_[v]; }
  bool splitByView() const { return !views_.empty(); }
  // Voxel index for each entry of the `indices` given to the constructor.
  const CompactIndices& pointVoxel() const { return point_voxel_; }
  // The heap memory the grid holds once built.
  std::size_t memoryBytes() const;

  // The occupied voxels among the 26 around v (precomputed once).
  const std::uint32_t* neighboursBegin(std::uint32_t v) const { return adjacency_.data() + adjacency_start_[v]; }
  const std::uint32_t* neighboursEnd(std::uint32_t v) const { return adjacency_.data() + adjacency_start_[v + 1]; }
  void neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    out.assign(neighboursBegin(v), neighboursEnd(v));
  }
  // Unit surface normal per voxel from the points of its 3x3x3 neighbourhood; zero
  // where those points are not clearly flat (noise thicker than the neighbourhood,
  // or an edge), so that callers can skip a normal test there. Sign arbitrary.
  // Computed once with the grid (the planes and cylinders stages both ask).
  const std::vector<Eigen::Vector3f>& neighbourhoodNormals() const { return normals_; }
  const Eigen::Vector3f& neighbourhoodNormal(std::uint32_t v) const { return normals_[v]; }

 private:
  static std::uint64_t key(int ix, int iy, int iz);
  void sumMoments(const PointCloud& cloud, const CompactIndices& indices, const Progress* progress);
  // `keys`: each voxel's cell key (VoxelNumbering::keys).
  void buildAdjacency(const std::vector<std::uint64_t>& keys);
  void computeNormals();

  double voxel_size_ = 0.005;
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> centroids_;
  // Compact moments relative to each voxel's own cell corner: floats are exact
  // enough there, and the grid stays small (memory traffic dominates its cost).
  struct LocalMoments {
    float n = 0;
    float sx = 0, sy = 0, sz = 0;
    float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  };
  std::vector<LocalMoments> moments_;
  std::vector<std::array<int, 3>> cells_;
  std::vector<std::uint32_t> views_;  // per voxel, only when split by capture
  CompactIndices point_voxel_;
  std::vector<std::uint32_t> adjacency_, adjacency_start_{0};
  std::vector<Eigen::Vector3f> normals_;
};

}  // namespace seamline::edges
