#pragma once
// A view's surface for registration: voxel centroids with unit normals pointing
// to the side the view's sensor saw them from, and a hash grid to find the
// nearest of them.
#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/types.h"

namespace seamline::registration {

struct SurfaceSamples {
  std::vector<Eigen::Vector3d> points;   // m
  std::vector<Eigen::Vector3d> normals;  // unit, towards the sensor; zero where the surface is not flat
};

// The finite points of `cloud` from index `begin` to `end` mapped by `pose`,
// averaged per voxel of `voxel` m; normals from the samples within 2.5 voxels,
// turned towards `sensor` (in the same frame as the mapped points).
SurfaceSamples sampleSurface(const PointCloud& cloud, std::size_t begin, std::size_t end, const Eigen::Isometry3d& pose,
                             double voxel, const Eigen::Vector3d& sensor);

// The nearest sample within a radius, among those whose normal agrees.
class SampleGrid {
 public:
  SampleGrid(const SurfaceSamples& samples, double cell);
  // -1 when no sample with a normal within `min_cos` of `normal` lies within `radius` of q.
  std::int64_t nearest(const Eigen::Vector3d& q, const Eigen::Vector3d& normal, double radius, double min_cos) const;

 private:
  const SurfaceSamples& samples_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace seamline::registration
