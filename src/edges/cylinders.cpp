#include "edges/cylinders.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/angles.h"
#include "edges/plane_extraction.h"
#include "edges/plane_model.h"

namespace seamline::edges {

namespace {

// A cylinder through two oriented points: the axis is across both normals, the
// centre where the normal lines meet in the plane across the axis.
bool cylinderThrough(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1, const Eigen::Vector3d& p2,
                     const Eigen::Vector3d& n2, CylinderModel& out) {
  Eigen::Vector3d a = n1.cross(n2);
  const double s = a.norm();
  if (s < std::sin(5 * kDeg)) return false;
  a /= s;
  auto flat = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(a) * a); };
  const Eigen::Vector3d q1 = flat(p1), q2 = flat(p2), m1 = flat(n1), m2 = flat(n2);
  Eigen::Matrix<double, 3, 2> A;
  A.col(0) = m1;
  A.col(1) = -m2;
  const Eigen::Vector2d st = (A.transpose() * A).ldlt().solve(A.transpose() * (q2 - q1));
  const Eigen::Vector3d c1 = q1 + st[0] * m1, c2 = q2 + st[1] * m2;
  const double r1 = (q1 - c1).norm(), r2 = (q2 - c2).norm();
  if (std::abs(r1 - r2) > 0.25 * std::max(r1, r2)) return false;
  out.point = 0.5 * (c1 + c2) + p1.dot(a) * a;
  out.axis = a;
  out.radius = 0.5 * (r1 + r2);
  return true;
}

// Gauss-Newton on the weighted surface distances: the axis point moves across
// the axis, the axis turns, the radius changes (5 unknowns).
bool refineCylinder(const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& w, CylinderModel& m,
                    double* rms = nullptr) {
  if (pts.size() < 8) return false;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    centroid += w[i] * pts[i];
    wsum += w[i];
  }
  centroid /= wsum;
  CylinderModel cur = m;
  cur.point += (centroid - cur.point).dot(cur.axis) * cur.axis;
  for (int it = 0; it < 10; ++it) {
    Eigen::Vector3d e1, e2;
    unitBasis(cur.axis, e1, e2);
    Eigen::Matrix<double, 5, 5> H = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> g = Eigen::Matrix<double, 5, 1>::Zero();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3d d = pts[i] - cur.point;
      const double along = d.dot(cur.axis);
      const Eigen::Vector3d v = d - along * cur.axis;
      const double rho = v.norm();
      if (rho < 1e-9) continue;
      const Eigen::Vector3d u = v / rho;
      Eigen::Matrix<double, 5, 1> J;
      J << -u.dot(e1), -u.dot(e2), -along * u.dot(e1), -along * u.dot(e2), -1.0;
      const double r = rho - cur.radius;
      H += w[i] * J * J.transpose();
      g += w[i] * J * r;
    }
    H.diagonal() *= 1.0 + 1e-6;
    const Eigen::Matrix<double, 5, 1> delta = H.ldlt().solve(-g);
    if (!delta.allFinite()) return false;
    cur.point += delta[0] * e1 + delta[1] * e2;
    cur.axis = (cur.axis + delta[2] * e1 + delta[3] * e2).normalized();
    cur.radius += delta[4];
    cur.point += (centroid - cur.point).dot(cur.axis) * cur.axis;
    if (delta.norm() < 1e-9) break;
  }
  if (!(cur.radius > 0) || !cur.point.allFinite()) return false;
  if (rms) {
    double s = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) s += w[i] * std::pow(cur.surfaceDistance(pts[i]), 2);
    *rms = std::sqrt(s / wsum);
  }
  m = cur;
  return true;
}

// Voxels within the threshold of the surface whose local normal agrees.
bool onCylinder(const CylinderModel& m, const Eigen::Vector3d& c, const Eigen::Vector3f& n, double thr, double cosTol) {
  if (std::abs(m.surfaceDistance(c)) >= thr) return false;
  if (n.isZero()) return true;
  return std::abs(n.cast<double>().dot(m.radial(c))) >= cosTol;
}

double areaOf(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels,
              const std::vector<Eigen::Vector3f>& normal, const std::vector<std::int32_t>& slot) {
  double a = 0;
  for (std::uint32_t v : voxels) {
    const Eigen::Vector3f& n = normal[slot[v]];
    a += voxelArea(1, grid.voxelSize(), n.isZero() ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(n.cast<double>()));
  }
  return a;
}

// Full-resolution inliers of the cylinders, then a refit on them.
void assignCylinderPoints(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                          std::vector<FoundCylinder>& cylinders, double thr) {
  if (cylinders.empty()) return;
  std::vector<std::int16_t> label(grid.size(), -1);
  for (std::size_t k = 0; k < cylinders.size(); ++k)
    for (std::uint32_t v : cylinders[k].voxels) {
      label[v] = static_cast<std::int16_t>(k);
    }
  // One ring of neighbours: points at the patch's border.
  std::vector<std::int16_t> near = label;
  for (std::uint32_t v = 0; v < grid.size(); ++v)
    if (label[v] >= 0)
      for (auto it = grid.neighboursBegin(v); it != grid.neighboursEnd(v); ++it)
        if (near[*it] < 0) near[*it] = label[v];
  for (auto& c : cylinders) c.inliers.clear();
  const auto& pointVoxel = grid.pointVoxel();
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::int16_t l = near[pointVoxel[k]];
    if (l < 0) continue;
    if (std::abs(cylinders[l].model.surfaceDistance(cloud.points[kept[k]].cast<double>())) < thr)
      cylinders[l].inliers.push_back(kept[k]);
  }
  for (auto& c : cylinders) {
    // The points refine the radius to a fraction of the noise: at most 20 000 of them, evenly.
    std::vector<Eigen::Vector3d> pts;
    const std::size_t stride = std::max<std::size_t>(1, c.inliers.size() / 20000);
    for (std::size_t i = 0; i < c.inliers.size(); i += stride) pts.push_back(cloud.points[c.inliers[i]].cast<double>());
    const std::vector<double> w(pts.size(), 1.0);
    refineCylinder(pts, w, c.model, &c.rms);
  }
}

// Model choice by the evidence: the patch is also fitted by two planes (the
// best by seeded RANSAC on its voxel centroids within the cylinder's own rms
// scatter, then the best of the rest, each refit); the cylinder is kept only
// when the voxels' rms to it is below their rms to the nearer plane. Two faces
// of a box with a rounded edge turn by 90 deg and fit a big cylinder, but
// worse than their planes; a pipe's arc fits no two planes as well.
bool planesExplainBetter(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels, const CylinderModel& m) {
  if (voxels.size() < 12) return false;
  std::vector<Eigen::Vector3d> pts;
  double cyl = 0;
  for (std::uint32_t v : voxels) {
    pts.push_back(grid.centroid(v));
    cyl += std::pow(m.surfaceDistance(pts.back()), 2);
  }
  cyl = std::sqrt(cyl / double(pts.size()));
  const double band = std::max(2 * cyl, 0.5 * grid.voxelSize());
  std::mt19937_64 rng(0x9a7e5ULL);
  std::vector<std::uint8_t> taken(pts.size(), 0);
  std::vector<PlaneModel> planes;
  for (int k = 0; k < 2; ++k) {
    std::uniform_int_distribution<std::size_t> any(0, pts.size() - 1);
    std::size_t bestCount = 0;
    PlaneModel best;
    for (int h = 0; h < 60; ++h) {
      PlaneModel cand;
      const std::size_t i = any(rng), j = any(rng), l = any(rng);
      if (taken[i] || taken[j] || taken[l] || !planeThrough(pts[i], pts[j], pts[l], cand)) continue;
      std::size_t count = 0;
      for (std::size_t q = 0; q < pts.size(); ++q) count += !taken[q] && std::abs(cand.signedDistance(pts[q])) < band;
      if (count > bestCount) {
        bestCount = count;
        best = cand;
      }
    }
    if (bestCount < 3) break;
    Moments mo;
    for (std::size_t q = 0; q < pts.size(); ++q)
      if (!taken[q] && std::abs(best.signedDistance(pts[q])) < band) {
        mo.add(pts[q] - grid.reference());
        taken[q] = 1;
      }
    const PlaneFit fit = fitPlane(mo, grid.reference());
    planes.push_back(fit.ok ? fit.plane : best);
  }
  if (planes.empty()) return false;
  double two = 0;
  for (const auto& q : pts) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& pl : planes) d = std::min(d, std::abs(pl.signedDistance(q)));
    two += d * d;
  }
  return std::sqrt(two / double(pts.size())) < cyl;
}

// The voxels a cylinder may take, each with its neighbourhood normal.
struct Candidates {
  std::vector<std::int32_t> slot;  // per voxel: its index into normal, -1 for none
  std::vector<Eigen::Vector3f> normal;
  std::vector<std::uint32_t> pool;  // the voxels still free to take
  void add(std::uint32_t v, const Eigen::Vector3f& n) {
    slot[v] = static_cast<std::int32_t>(normal.size());
    normal.push_back(n);
    pool.push_back(v);
  }
};

// Whether a plane's local normals fan out (cosFanned: the cosine of their
// largest rms spread): a plane hypothesis tangent to a pipe takes a strip of it.
bool fansOut(const VoxelGrid& grid, const Plane& pl, double cosFanned) {
  if (pl.voxels.size() > 20000) return false;  // a table, not a strip of a pipe
  // Judged on at most 400 of its voxels (evenly), normals of all only when fanned.
  const std::size_t stride = std::max<std::size_t>(1, pl.voxels.size() / 400);
  double sum = 0;
  std::size_t clear = 0, judged = 0;
  for (std::size_t i = 0; i < pl.voxels.size(); i += stride) {
    const Eigen::Vector3f n = grid.neighbourhoodNormal(pl.voxels[i]);
    ++judged;
    if (n.isZero()) continue;
    sum += std::pow(n.cast<double>().dot(pl.model.normal), 2);
    ++clear;
  }
  // Noise thicker than the neighbourhood leaves most normals unclear: no judgement then.
  return !(clear * 2 < judged || sum >= cosFanned * cosFanned * double(clear));
}

// Candidates: voxels of no plane, with a clear local normal (a 30 mm pipe is
// flat enough over a 3 x 3 x 3 neighbourhood of 5 mm voxels to have one), and
// the voxels of planes whose local normals fan out: a plane hypothesis tangent
// to a pipe takes a strip of it (+-30 deg of its surface at the normal test).
// isFanned gets, per plane, whether it gave its voxels.
Candidates gatherCandidates(const VoxelGrid& grid, const std::vector<Plane>& planes,
                            std::vector<std::uint8_t>& isFanned) {
  const std::size_t M = grid.size();
  std::vector<std::uint8_t> taken(M, 0);
  for (const auto& pl : planes)
    for (std::uint32_t v : pl.voxels) taken[v] = 1;
  Candidates cand;
  cand.slot.assign(M, -1);
  for (std::uint32_t v = 0; v < M; ++v)
    if (!taken[v]) cand.add(v, grid.neighbourhoodNormal(v));
  const double fanned = std::cos(10.0 * kDeg);  // rms spread of a flat face's normals: 2-4 deg
  isFanned.assign(planes.size(), 0);
  for (std::size_t k = 0; k < planes.size(); ++k) {
    if (!fansOut(grid, planes[k], fanned)) continue;
    isFanned[k] = 1;
    for (std::uint32_t v : planes[k].voxels) cand.add(v, grid.neighbourhoodNormal(v));
  }
  auto& normal = cand.normal;
  auto& slot = cand.slot;
  cand.pool.erase(
      std::remove_if(cand.pool.begin(), cand.pool.end(), [&](std::uint32_t v) { return normal[slot[v]].isZero(); }),
      cand.pool.end());
  return cand;
}

// What a hypothesis is judged with; lengths in the cloud's units.
struct CylinderSearch {
  const VoxelGrid& grid;
  const CylinderParams& p;
  const Candidates& cand;
  double thr;        // largest surface distance of an inlier voxel
  double cosTol;     // cosine of the largest normal deviation
  double minRadius;  // p.min_radius, at least two voxels
  bool on(const CylinderModel& m, std::uint32_t v) const {
    return onCylinder(m, grid.centroid(v), cand.normal[cand.slot[v]], thr, cosTol);
  }
};

// The best of p.hypotheses cylinders through two oriented pool voxels, scored
// by its inliers among a sample of the pool (bestScore: their number).
CylinderModel bestHypothesis(const CylinderSearch& s, const std::vector<std::uint32_t>& pool, std::mt19937_64& rng,
                             std::uniform_int_distribution<std::size_t>& any, std::vector<std::uint32_t>& sample,
                             std::size_t& bestScore) {
  const VoxelGrid& grid = s.grid;
  const CylinderParams& p = s.p;
  const double vs = grid.voxelSize();
  const auto& normal = s.cand.normal;
  const auto& slot = s.cand.slot;
  sample.resize(std::min<std::size_t>(3000, pool.size()));
  for (auto& v : sample) v = pool[any(rng)];
  CylinderModel best;
  bestScore = 0;
  for (int h = 0; h < p.hypotheses; ++h) {
    const std::uint32_t a = pool[any(rng)];
    std::uint32_t b = a;
    for (int tries = 0; tries < 20; ++tries) {
      const std::uint32_t c = pool[any(rng)];
      const double d = (grid.centroid(c) - grid.centroid(a)).norm();
      if (d > 2 * vs && d < 2 * p.max_radius) {
        b = c;
        break;
      }
    }
    if (b == a) continue;
    CylinderModel m;
    if (!cylinderThrough(grid.centroid(a), normal[slot[a]].cast<double>(), grid.centroid(b),
                         normal[slot[b]].cast<double>(), m))
      continue;
    if (m.radius < s.minRadius || m.radius > p.max_radius) continue;
    std::size_t score = 0;
    for (std::uint32_t v : sample) score += s.on(m, v);
    if (score > bestScore) {
      bestScore = score;
      best = m;
    }
  }
  return best;
}

// Refit on the inliers a few times; inliers gets the pool voxels on the result.
CylinderModel refitOnInliers(const CylinderSearch& s, CylinderModel model, const std::vector<std::uint32_t>& pool,
                             std::vector<std::uint32_t>& inliers) {
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> w;
  for (int it = 0; it < 4; ++it) {
    inliers.clear();
    for (std::uint32_t v : pool)
      if (s.on(model, v)) inliers.push_back(v);
    if (it == 3) break;
    pts.clear();
    w.clear();
    for (std::uint32_t v : inliers) {
      pts.push_back(s.grid.centroid(v));
      w.push_back(s.grid.count(v));
    }
    CylinderModel refined = model;
    if (!refineCylinder(pts, w, refined) || refined.radius < s.minRadius || refined.radius > s.p.max_radius) break;
    model = refined;
  }
  return model;
}

// The largest connected patch of the inliers. stamp marks the voxels of a round
// (round and round - 1); round moves on by two, so stamp needs no reset.
std::vector<std::uint32_t> biggestPatch(const VoxelGrid& grid, const std::vector<std::uint32_t>& inliers,
                                        std::vector<std::uint32_t>& stamp, std::uint32_t& round,
                                        std::vector<std::uint32_t>& queue) {
  ++round;
  for (std::uint32_t v : inliers) stamp[v] = round;
  std::vector<std::uint32_t> biggest;
  for (std::uint32_t seed : inliers) {
    if (stamp[seed] != round) continue;
    stamp[seed] = round - 1;
    queue.assign(1, seed);
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (auto it = grid.neighboursBegin(queue[q]); it != grid.neighboursEnd(queue[q]); ++it)
        if (stamp[*it] == round) {
          stamp[*it] = round - 1;
          queue.push_back(*it);
        }
    if (queue.size() > biggest.size()) biggest = queue;
  }
  ++round;
  return biggest;
}

// The angle (radians) the voxels cover around the axis: 2 pi less the widest gap.
double turnAround(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels, const CylinderModel& model) {
  if (voxels.empty()) return 0;
  Eigen::Vector3d e1, e2;
  unitBasis(model.axis, e1, e2);
  std::vector<double> ang;
  for (std::uint32_t v : voxels) {
    const Eigen::Vector3d r = model.radial(grid.centroid(v));
    ang.push_back(std::atan2(r.dot(e2), r.dot(e1)));
  }
  std::sort(ang.begin(), ang.end());
  double gap = ang.front() + 2 * M_PI - ang.back();
  for (std::size_t i = 1; i < ang.size(); ++i) gap = std::max(gap, ang[i] - ang[i - 1]);
  return 2 * M_PI - gap;
}

// Seen from outside: the surface's outward normal faces the sensor (no viewpoint: no judgement).
bool seenFromOutside(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels, const CylinderModel& model,
                     const Eigen::Vector3d* viewpoint) {
  std::size_t facing = 0;
  if (viewpoint)
    for (std::uint32_t v : voxels) facing += model.radial(grid.centroid(v)).dot(*viewpoint - grid.centroid(v)) > 0;
  return !viewpoint || facing * 10 >= voxels.size() * 7;
}

// Planes that are strips of a pipe (a hypothesis tangent to it, its normals
// fanned out) belong to it: their voxels move to the cylinder.
void absorbFannedStrips(const VoxelGrid& grid, std::vector<FoundCylinder>& found, std::vector<Plane>& planes,
                        std::vector<std::uint8_t>& isFanned, double thr) {
  for (auto& c : found) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < planes.size(); ++i) {
      std::size_t on = 0;
      for (std::uint32_t v : planes[i].voxels) on += std::abs(c.model.surfaceDistance(grid.centroid(v))) < thr;
      if (isFanned[i] && !planes[i].voxels.empty() && on * 10 >= planes[i].voxels.size() * 7) {
        c.voxels.insert(c.voxels.end(), planes[i].voxels.begin(), planes[i].voxels.end());
        continue;
      }
      if (k != i) {
        planes[k] = std::move(planes[i]);
        isFanned[k] = isFanned[i];
      }
      ++k;
    }
    planes.resize(k);
    isFanned.resize(k);
    std::sort(c.voxels.begin(), c.voxels.end());
  }
}

}  // namespace

Eigen::Vector3d CylinderModel::radial(const Eigen::Vector3d& p) const {
  Eigen::Vector3d r = p - point;
  r -= r.dot(axis) * axis;
  const double n = r.norm();
  return n > 1e-12 ? Eigen::Vector3d(r / n) : Eigen::Vector3d::UnitX();
}

std::vector<FoundCylinder> findCylinders(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                                         std::vector<Plane>& planes, const CylinderParams& p, double thr,
                                         const Eigen::Vector3d* viewpoint, Progress* progress) {
  std::vector<FoundCylinder> found;
  if (!p.enabled) return found;
  const std::size_t M = grid.size();
  std::vector<std::uint8_t> isFanned;
  Candidates cand = gatherCandidates(grid, planes, isFanned);
  std::vector<std::uint32_t>& pool = cand.pool;
  const double vs = grid.voxelSize();
  // Below two voxels a radius is not told from the rounded rim of a plate's
  // edge (a 10 mm wall's top fits a 5 mm bar at 5 mm voxels).
  const double minRadius = std::max(p.min_radius, 2 * vs);
  const CylinderSearch search{grid, p, cand, thr, std::cos(p.normal_tolerance_deg * kDeg), minRadius};
  std::mt19937_64 rng(0x5eedULL);
  std::vector<std::uint32_t> sample, inliers, queue;
  std::vector<std::uint32_t> stamp(M, 0);
  std::uint32_t round = 0;
  int failures = 0;
  std::vector<std::uint8_t> drop(M, 0);  // voxels leaving the pool this round (reset after use)
  while (static_cast<int>(found.size()) < p.max_cylinders && failures < 3 &&
         static_cast<double>(pool.size()) * vs * vs >= p.min_area) {
    checkCancelled(progress);
    std::uniform_int_distribution<std::size_t> any(0, pool.size() - 1);
    std::size_t bestScore = 0;
    const CylinderModel best = bestHypothesis(search, pool, rng, any, sample, bestScore);
    if (bestScore < 10) break;
    // Refit on the inliers a few times, then keep the largest connected patch.
    const CylinderModel model = refitOnInliers(search, best, pool, inliers);
    const std::vector<std::uint32_t> biggest = biggestPatch(grid, inliers, stamp, round, queue);
    const double area = areaOf(grid, biggest, cand.normal, cand.slot);
    // A cylinder is told from a plane by its curvature: the patch must turn by
    // at least 90 deg around the axis (a noisy plane strip, or a fillet and its
    // two faces, fit big radii over less; one view of a pipe shows 120-180 deg).
    const double turn = turnAround(grid, biggest, model);
    const bool outside = seenFromOutside(grid, biggest, model, viewpoint);
    if (area < p.min_area || turn < 90 * kDeg || !outside || planesExplainBetter(grid, biggest, model)) {
      ++failures;
      for (std::uint32_t v : (biggest.size() >= 3 ? biggest : inliers)) drop[v] = 1;
    } else {
      failures = 0;
      FoundCylinder c;
      c.model = model;
      c.voxels = biggest;
      c.area = area;
      for (std::uint32_t v : biggest) drop[v] = 1;
      found.push_back(std::move(c));
    }
    pool.erase(std::remove_if(pool.begin(), pool.end(), [&](std::uint32_t v) { return drop[v] != 0; }), pool.end());
    for (std::uint32_t v : biggest) drop[v] = 0;
    for (std::uint32_t v : inliers) drop[v] = 0;
  }

  // The points refine the radius to a fraction of the noise; a cylinder that
  // then leaves the limits was an edge's rim or a curved plate, not a pipe.
  assignCylinderPoints(cloud, kept, grid, found, thr);
  found.erase(std::remove_if(found.begin(), found.end(),
                             [&](const FoundCylinder& c) {
                               return c.model.radius < minRadius || c.model.radius > p.max_radius ||
                                      c.inliers.size() < 20;
                             }),
              found.end());
  absorbFannedStrips(grid, found, planes, isFanned, thr);
  for (std::size_t i = 0; i < found.size(); ++i) found[i].id = static_cast<int>(i);
  return found;
}

}  // namespace seamline::edges
