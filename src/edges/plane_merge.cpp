#include "edges/plane_merge.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edges/plane_extraction.h"
#include "edges/plane_model.h"

namespace seamline::edges {

namespace {

Eigen::Vector3d voxelCentroid(const VoxelGrid& grid, const Plane& p) {
  Moments m;
  for (std::uint32_t v : p.voxels) m.add(grid.moments(v));
  return m.n > 0 ? Eigen::Vector3d(grid.reference() + m.sum / m.n) : Eigen::Vector3d::Zero();
}

std::uint64_t cellKey(double a, double b, double inv) {
  const auto ia = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(a * inv)) + (1 << 30));
  const auto ib = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(b * inv)) + (1 << 30));
  return (ia << 32) | ib;
}

}  // namespace

namespace {

// The side of `p` holding more of the other planes' voxels beyond the band:
// where the other surfaces are is where the sensor could see them from.
void guessSide(const VoxelGrid& grid, std::vector<Plane>& planes, Plane& p, double on_plane_distance) {
  double front = 0, back = 0;
  for (const auto& q : planes) {
    if (&q == &p) continue;
    for (std::uint32_t v : q.voxels) {
      const double d = p.model.signedDistance(grid.centroid(v));
      if (d > on_plane_distance)
        front += grid.count(v);
      else if (d < -on_plane_distance)
        back += grid.count(v);
    }
  }
  if (back > front) p.model.flip();
}

// Whether the face p standing on the oriented plane q shows p's side: q's
// voxels next to their line lie in front of p (q is seen there) and not behind
// it (the part hides q), voxels counting more the closer they are to the line.
// margin (0..1]: how clearly; flip: p faces the wrong way. False: p does not
// stand on q, or q has no voxels there.
bool sideOnStandingPlane(const VoxelGrid& grid, const Plane& p, const Plane& q, double near, double threshold,
                         double& margin, bool& flip) {
  const double minSine = std::sin(20.0 * M_PI / 180.0);
  const Eigen::Vector3d u = p.model.normal.cross(q.model.normal);
  const double u2 = u.squaredNorm();
  if (u2 < minSine * minSine) return false;
  const Eigen::Vector3d dir = u / std::sqrt(u2);
  const Eigen::Vector3d point = ((-p.model.d) * q.model.normal.cross(u) + (-q.model.d) * u.cross(p.model.normal)) / u2;
  auto distToLine = [&](const Eigen::Vector3d& c) {
    const Eigen::Vector3d r = c - point;
    return (r - r.dot(dir) * dir).norm();
  };
  // p must stand on q: p's voxels next to the line lie in front of q.
  int above = 0, below = 0;
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (std::uint32_t v : p.voxels) {
    const Eigen::Vector3d c = grid.centroid(v);
    if (distToLine(c) >= near) continue;
    const double sd = q.model.signedDistance(c);
    above += sd > threshold;
    below += sd < -threshold;
    const double t = (c - point).dot(dir);
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
  }
  if (above < 3 || above <= 2 * below) return false;
  // Only along p's own stretch of the line: beyond its ends q lies on both sides.
  t0 -= near;
  t1 += near;
  double front = 0, back = 0;
  for (std::uint32_t v : q.voxels) {
    const Eigen::Vector3d c = grid.centroid(v);
    const double dl = distToLine(c);
    const double t = (c - point).dot(dir);
    if (dl >= near || t < t0 || t > t1) continue;
    const double sd = p.model.signedDistance(c);
    const double weight = near - dl;
    if (sd > threshold)
      front += weight;
    else if (sd < -threshold)
      back += weight;
  }
  margin = std::abs(front - back) / std::max(front + back, 1e-12);
  flip = back > front;
  return front + back > 0;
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
    guessSide(grid, planes, p, on_plane_distance);
    p.oriented_by_viewpoint = false;
  }
}

void orientPlanesByViews(const VoxelGrid& grid, const CompactIndices& kept, std::vector<Plane>& planes,
                         const std::vector<PointCloud::View>& views, double on_plane_distance) {
  if (views.size() <= 1) {
    orientPlanes(grid, planes,
                 views.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(views.front().origin.cast<double>()),
                 on_plane_distance);
    return;
  }
  const std::size_t P = planes.size();
  std::vector<std::int32_t> label(grid.size(), -1);
  for (std::size_t k = 0; k < P; ++k)
    for (std::uint32_t v : planes[k].voxels) label[v] = static_cast<std::int32_t>(k);
  // Per plane and view: is the view's sensor in front, behind, or on the plane.
  std::vector<std::int8_t> side(P * views.size(), 0);
  for (std::size_t k = 0; k < P; ++k)
    for (std::size_t w = 0; w < views.size(); ++w) {
      const double s = planes[k].model.signedDistance(views[w].origin.cast<double>());
      side[k * views.size() + w] = s > on_plane_distance ? 1 : (s < -on_plane_distance ? -1 : 0);
    }
  // One vote per point, for the side of the sensor that saw it (kept is sorted).
  std::vector<std::int64_t> votes(P, 0), voters(P, 0);
  const auto& pointVoxel = grid.pointVoxel();
  std::size_t w = 0;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    while (w + 1 < views.size() && kept[k] >= views[w + 1].begin) ++w;
    const std::int32_t l = label[pointVoxel[k]];
    if (l < 0) continue;
    const std::int8_t s = side[static_cast<std::size_t>(l) * views.size() + w];
    votes[l] += s;
    voters[l] += s != 0;
  }
  for (std::size_t k = 0; k < P; ++k) {
    if (voters[k] == 0) {
      guessSide(grid, planes, planes[k], on_plane_distance);
      planes[k].oriented_by_viewpoint = false;
      continue;
    }
    if (votes[k] < 0) planes[k].model.flip();
    planes[k].oriented_by_viewpoint = true;
  }
}

void orientPlanesFromData(const VoxelGrid& grid, std::vector<Plane>& planes, double near, double threshold) {
  const std::size_t P = planes.size();
  if (P == 0) return;
  std::size_t support = 0;
  for (std::size_t k = 1; k < P; ++k)
    if (planes[k].voxels.size() > planes[support].voxels.size()) support = k;
  std::vector<std::uint8_t> done(P, 0);
  // The support faces where the parts stand: the side with more of the others.
  guessSide(grid, planes, planes[support], 2 * near);
  planes[support].oriented_by_viewpoint = true;
  done[support] = 1;
  // Surfaces parallel to the support (plates, part tops) are seen from the same side.
  const Eigen::Vector3d ns = planes[support].model.normal;
  const double cosParallel = std::cos(30.0 * M_PI / 180.0);
  for (std::size_t k = 0; k < P; ++k) {
    if (done[k] || std::abs(planes[k].model.normal.dot(ns)) < cosParallel) continue;
    if (planes[k].model.normal.dot(ns) < 0) planes[k].model.flip();
    planes[k].oriented_by_viewpoint = true;
    done[k] = 1;
  }
  // A face standing on an oriented plane takes its side from it (sideOnStandingPlane).
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t k = 0; k < P; ++k) {
      if (done[k]) continue;
      Plane& p = planes[k];
      double bestMargin = 0;
      bool bestFlip = false;
      for (std::size_t j = 0; j < P; ++j) {
        double margin = 0;
        bool flip = false;
        if (!done[j] || !sideOnStandingPlane(grid, p, planes[j], near, threshold, margin, flip)) continue;
        if (margin > bestMargin) {
          bestMargin = margin;
          bestFlip = flip;
        }
      }
      if (bestMargin > 0.2) {
        if (bestFlip) p.model.flip();
        p.oriented_by_viewpoint = true;
        done[k] = 1;
        changed = true;
      }
    }
  }
  for (std::size_t k = 0; k < P; ++k) {
    if (done[k]) continue;
    guessSide(grid, planes, planes[k], 2 * near);
    planes[k].oriented_by_viewpoint = false;
  }
}

double footprintOverlap(const VoxelGrid& grid, const Plane& big, const Plane& small) {
  Eigen::Vector3d e1, e2;
  unitBasis(big.model.normal, e1, e2);
  const double inv = 1.0 / grid.voxelSize();
  // The big plane's footprint cells in one open-addressed table: a node-based
  // set cost one allocation per voxel (40 k a run, most of the pipeline's).
  constexpr std::uint64_t kFree = ~std::uint64_t(0);  // no key: cellKey stays below 2^63
  std::size_t cap = 16;
  while (cap < 2 * big.voxels.size()) cap *= 2;
  std::vector<std::uint64_t> table(cap, kFree);
  const std::size_t mask = cap - 1;
  auto slot = [&](std::uint64_t k) {
    std::size_t s = static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
    while (table[s] != kFree && table[s] != k) s = (s + 1) & mask;
    return s;
  };
  for (std::uint32_t v : big.voxels) {
    const Eigen::Vector3d c = grid.centroid(v) - grid.reference();
    const std::uint64_t k = cellKey(c.dot(e1), c.dot(e2), inv);
    table[slot(k)] = k;
  }
  std::size_t hit = 0;
  for (std::uint32_t v : small.voxels) {
    const Eigen::Vector3d c = grid.centroid(v) - grid.reference();
    const std::uint64_t k = cellKey(c.dot(e1), c.dot(e2), inv);
    hit += table[slot(k)] == k;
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
