#include "registration/surface_samples.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "core/grid_key.h"

namespace seamline::registration {

namespace {

struct Accumulator {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
};

// Unit normal of the samples around sample i, or zero when they are not flat
// (an edge, a corner, too few).
Eigen::Vector3d normalAt(const SurfaceSamples& s, const std::vector<std::uint32_t>& near) {
  if (near.size() < 5) return Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::uint32_t j : near) mean += s.points[j];
  mean /= double(near.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::uint32_t j : near) cov += (s.points[j] - mean) * (s.points[j] - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();
  // Flat: the smallest spread well below the middle one.
  if (!(ev(0) < 0.1 * ev(1))) return Eigen::Vector3d::Zero();
  return es.eigenvectors().col(0);
}

}  // namespace

SurfaceSamples sampleSurface(const PointCloud& cloud, std::size_t begin, std::size_t end, const Eigen::Isometry3d& pose,
                             double voxel, const Eigen::Vector3d& sensor) {
  std::unordered_map<std::uint64_t, Accumulator> cells;
  cells.reserve((end - begin) / 4 + 16);
  for (std::size_t i = begin; i < end; ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!isFinite(p)) continue;
    const Eigen::Vector3d q = pose * p.cast<double>();
    Accumulator& a = cells[cellKey(q, voxel)];
    a.sum += q;
    ++a.n;
  }
  SurfaceSamples s;
  s.points.reserve(cells.size());
  for (const auto& [key, a] : cells) {
    (void)key;
    s.points.push_back(a.sum / a.n);
  }
  // A fixed order: the map's iteration order is not part of its contract.
  std::sort(s.points.begin(), s.points.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
  });
  s.normals.assign(s.points.size(), Eigen::Vector3d::Zero());
  const double radius = 2.5 * voxel;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byCell;
  for (std::size_t i = 0; i < s.points.size(); ++i) byCell[cellKey(s.points[i], radius)].push_back(std::uint32_t(i));
  std::vector<std::uint32_t> near;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    near.clear();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = byCell.find(cellKey(s.points[i], radius, dx, dy, dz));
          if (it == byCell.end()) continue;
          for (std::uint32_t j : it->second)
            if ((s.points[j] - s.points[i]).squaredNorm() <= radius * radius) near.push_back(j);
        }
    Eigen::Vector3d n = normalAt(s, near);
    if (n.dot(sensor - s.points[i]) < 0) n = -n;
    s.normals[i] = n;
  }
  return s;
}

SampleGrid::SampleGrid(const SurfaceSamples& samples, double cell) : samples_(samples), cell_(cell) {
  cells_.reserve(samples.points.size() / 2 + 16);
  for (std::size_t i = 0; i < samples.points.size(); ++i)
    cells_[cellKey(samples.points[i], cell_)].push_back(static_cast<std::uint32_t>(i));
}

std::int64_t SampleGrid::nearest(const Eigen::Vector3d& q, const Eigen::Vector3d& normal, double radius,
                                 double min_cos) const {
  const int reach = static_cast<int>(std::ceil(radius / cell_));
  double best = radius * radius;
  std::int64_t found = -1;
  for (int dx = -reach; dx <= reach; ++dx)
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dz = -reach; dz <= reach; ++dz) {
        const auto it = cells_.find(cellKey(q, cell_, dx, dy, dz));
        if (it == cells_.end()) continue;
        for (std::uint32_t j : it->second) {
          const double d2 = (samples_.points[j] - q).squaredNorm();
          if (d2 >= best || samples_.normals[j].dot(normal) < min_cos) continue;
          best = d2;
          found = j;
        }
      }
  return found;
}

}  // namespace seamline::registration
