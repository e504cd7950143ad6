#include "edges/plane_merge.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "edges/plane_extraction.h"

namespace seamline::edges {

namespace {

Eigen::Vector3d voxelCentroid(const VoxelGrid& grid, const Plane& p) {
  Moments m;
  for (std::uint32_t v : p.voxels) m.add(grid.moments(v));
  return m.n > 0 ? Eigen::Vector3d(grid.reference() + m.sum / m.n) : Eigen::Vector3d::Zero();
}

void basis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  e1 = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
  e2 = n.cross(e1);
}

std::uint64_t cellKey(double a, double b, double inv) {
  const auto ia = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(a * inv)) + (1 << 30));
  const auto ib = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(b * inv)) + (1 << 30));
  return (ia << 32) | ib;
}

}  // namespace

void orientPlanes(const VoxelGrid& grid, std::vector<Plane>& planes, const Eigen::Vector3d& viewpoint,
                  double on_plane_distance) {
  for (auto& p : planes) {
    const double s = p.model.signedDistance(viewpoint);
    if (std::abs(s) > on_plane_distance) {
      if (s < 0) p.model.flip();
      p.oriented_by_viewpoint = true;
      continue;
    }
    double front = 0, back = 0;
    for (const auto& q : planes) {
      if (&q == &p) continue;
      for (std::uint32_t v : q.voxels) {
        const double d = p.model.signedDistance(grid.centroid(v));
        if (d > on_plane_distance) front += grid.count(v);
        else if (d < -on_plane_distance) back += grid.count(v);
      }
    }
    if (back > front) p.model.flip();
    p.oriented_by_viewpoint = false;
  }
}

double footprintOverlap(const VoxelGrid& grid, const Plane& big, const Plane& small) {
  Eigen::Vector3d e1, e2;
  basis(big.model.normal, e1, e2);
  const double inv = 1.0 / grid.voxelSize();
  std::unordered_set<std::uint64_t> cells;
  cells.reserve(big.voxels.size() * 2);
  for (std::uint32_t v : big.voxels) {
    const Eigen::Vector3d c = grid.centroid(v) - grid.reference();
    cells.insert(cellKey(c.dot(e1), c.dot(e2), inv));
  }
  std::size_t hit = 0;
  for (std::uint32_t v : small.voxels) {
    const Eigen::Vector3d c = grid.centroid(v) - grid.reference();
    hit += cells.count(cellKey(c.dot(e1), c.dot(e2), inv));
  }
  return small.voxels.empty() ? 0.0 : double(hit) / double(small.voxels.size());
}

std::vector<Plane> mergePlanes(const VoxelGrid& grid, std::vector<Plane> planes, const MergeParams& params) {
  if (!params.enabled || planes.size() < 2) return planes;
  std::stable_sort(planes.begin(), planes.end(),
                   [](const Plane& a, const Plane& b) { return a.voxels.size() > b.voxels.size(); });
  const double cosMax = std::cos(params.max_angle_deg * M_PI / 180.0);
  std::vector<Eigen::Vector3d> centroids;
  for (const auto& p : planes) centroids.push_back(voxelCentroid(grid, p));
  std::vector<bool> gone(planes.size(), false);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (gone[i]) continue;
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t j = i + 1; j < planes.size(); ++j) {
        if (gone[j]) continue;
        Plane& a = planes[i];
        const Plane& b = planes[j];
        double dot = a.model.normal.dot(b.model.normal);
        // Opposite normals are a plate's two faces, unless the side was only guessed.
        if (!(a.oriented_by_viewpoint && b.oriented_by_viewpoint)) dot = std::abs(dot);
        if (dot < cosMax) continue;
        if (std::abs(a.model.signedDistance(centroids[j])) > params.max_distance ||
            std::abs(b.model.signedDistance(centroids[i])) > params.max_distance)
          continue;
        if (footprintOverlap(grid, a, b) < params.min_overlap) continue;
        a.voxels.insert(a.voxels.end(), b.voxels.begin(), b.voxels.end());
        a.area += b.area;
        if (params.refit) {
          const PlaneFit fit = refitFromVoxels(grid, a.voxels);
          if (fit.ok) {
            const bool flip = fit.plane.normal.dot(a.model.normal) < 0;
            a.model = fit.plane;
            if (flip) a.model.flip();
            a.rms = fit.rms;
          }
        }
        centroids[i] = voxelCentroid(grid, a);
        gone[j] = true;
        changed = true;
      }
    }
  }
  std::vector<Plane> out;
  for (std::size_t i = 0; i < planes.size(); ++i)
    if (!gone[i]) out.push_back(std::move(planes[i]));
  return out;
}

}  // namespace seamline::edges
