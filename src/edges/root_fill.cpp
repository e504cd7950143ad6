#include "edges/root_fill.h"
#include "core/angles.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace seamline::edges {

namespace {

double distanceToLine(const Eigen::Vector3d& c, const Line3& line) {
  const Eigen::Vector3d r = c - line.point;
  return (r - r.dot(line.dir) * line.dir).norm();
}

bool nonParallel(const PlaneModel& a, const PlaneModel& b, double min_angle_deg) {
  const double angle = std::acos(std::clamp(a.normal.dot(b.normal), -1.0, 1.0));
  return angle >= min_angle_deg * kDeg && angle <= M_PI - min_angle_deg * kDeg;
}

// Voxels of `p` within `reach` of the line and with t in [t0, t1].
int voxelsNear(const VoxelGrid& grid, const Plane& p, const Line3& line, double reach, double t0, double t1) {
  int n = 0;
  for (std::uint32_t v : p.voxels) {
    const double t = (grid.centroid(v) - line.point).dot(line.dir);
    n += t >= t0 && t <= t1 && distanceToLine(grid.centroid(v), line) < reach;
  }
  return n;
}

// A piece (its voxel centroids) lies in the concave corner of `a` and `b`,
// along their line: within `reach` of it, in front of both (up to the threshold
// for a tenth), and both faces are seen near the line along its stretch.
bool inCorner(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels, const Plane& a, const Plane& b,
              const Line3& line, double reach, double threshold, int min_points) {
  if (voxels.empty()) return false;
  std::size_t far = 0, behind = 0;
  double sa = 0, sb = 0;
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (std::uint32_t v : voxels) {
    const Eigen::Vector3d c = grid.centroid(v);
    far += distanceToLine(c, line) > reach;
    const double da = a.model.signedDistance(c), db = b.model.signedDistance(c);
    behind += da < -threshold || db < -threshold;
    sa += da;
    sb += db;
    const double t = (c - line.point).dot(line.dir);
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
  }
  if (far * 20 > voxels.size() || behind * 10 > voxels.size() || sa <= 0 || sb <= 0) return false;
  return voxelsNear(grid, a, line, reach, t0, t1) >= min_points &&
         voxelsNear(grid, b, line, reach, t0, t1) >= min_points;
}

template <class Piece>
bool inSomeCorner(const std::vector<Plane>& planes, int self, const Piece& accept, const FillParams& p) {
  const int P = static_cast<int>(planes.size());
  for (int i = 0; i < P; ++i)
    for (int j = i + 1; j < P; ++j) {
      if (i == self || j == self || !nonParallel(planes[i].model, planes[j].model, p.min_plane_angle_deg)) continue;
      Line3 line;
      if (!intersectPlanes(planes[i].model, planes[j].model, line)) continue;
      if (accept(planes[i], planes[j], line)) return true;
    }
  return false;
}

// A narrow strip joining two parallel planes at a slant (their step's edge,
// smeared by the sensor's correlation window into a ramp): within max_fill of
// both along its width, at least 20 deg from square to them (a plate's own edge
// face is square), smaller than both, and both have voxels next to it. The step
// is at least two thresholds high; down to the support (the biggest plane, the
// table the parts stand on) 1.5, the least two planes are told apart by: a
// 10 mm plate's face on a table is smeared into such a ramp by a 9 px window at
// 0.7 m, and the ramp's line with the table lies 4 mm off the plate's edge.
// Between two plates it may be a lap's edge face tilted by noise, which the lap
// needs; but a strip nearer the plates than square (a slope under 45 deg to
// them) is no face: 1.5 there too (an 8 mm lap's upper edge taken as a 40 deg
// strip kept the lap's boundaries too far apart for a seam).
bool isStepRamp(const VoxelGrid& grid, const std::vector<Plane>& planes, std::size_t s, std::size_t support,
                const FillParams& p) {
  const Plane& S = planes[s];
  std::vector<std::uint8_t> nearS;  // voxels next to the strip's, built on first use
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      if (i == s || j == s) continue;
      const Plane& a = planes[i];
      const Plane& b = planes[j];
      if (a.model.normal.dot(b.model.normal) < std::cos(10 * kDeg)) continue;
      if (S.voxels.size() >= std::min(a.voxels.size(), b.voxels.size())) continue;
      const double slant = std::abs(S.model.normal.dot(a.model.normal));
      if (slant < std::sin(20 * kDeg) || slant > std::cos(p.min_plane_angle_deg * kDeg)) continue;
      // Between the two: each voxel within the step's height of both planes, and the
      // step lower than max_fill.
      // (Planes have no centroid before their points are assigned: b's voxels give it.)
      const double step = std::abs(a.model.signedDistance(grid.meanCentroid(b.voxels)));
      const bool slope = slant > std::cos(45 * kDeg);  // nearer the plates than square: no face
      if (step > p.max_fill || step < (i == support || j == support || slope ? 1.5 : 2.0) * p.threshold) continue;
      std::size_t between = 0;
      for (std::uint32_t v : S.voxels) {
        const Eigen::Vector3d c = grid.centroid(v);
        const double da = std::abs(a.model.signedDistance(c)), db = std::abs(b.model.signedDistance(c));
        between += da <= step + p.threshold && db <= step + p.threshold;
      }
      if (between * 10 < S.voxels.size() * 9) continue;
      // It joins them along its length: each has voxels next to the strip's,
      // at least a quarter as many as the other. A bevel down to a root on the
      // table is no ramp: the table meets it at the root only, if at all (a
      // 25 mm bevel had 8 table voxels beside it against the top's 73, and was
      // taken out; smeared steps have 0.65 and more).
      if (nearS.empty()) {
        nearS.assign(grid.size(), 0);
        for (std::uint32_t v : S.voxels)
          for (auto it = grid.neighboursBegin(v); it != grid.neighboursEnd(v); ++it) nearS[*it] = 1;
      }
      int na = 0, nb = 0;
      for (std::uint32_t v : a.voxels) na += nearS[v];
      for (std::uint32_t v : b.voxels) nb += nearS[v];
      if (std::min(na, nb) >= p.min_points && 4 * std::min(na, nb) >= std::max(na, nb)) return true;
    }
  return false;
}

}  // namespace

std::vector<std::int16_t> voxelLabels(const VoxelGrid& grid, const std::vector<Plane>& planes) {
  std::vector<std::int16_t> label(grid.size(), -1);
  for (std::size_t k = 0; k < planes.size(); ++k)
    for (std::uint32_t v : planes[k].voxels) label[v] = static_cast<std::int16_t>(k);
  return label;
}

std::vector<std::uint32_t> removeRootFillPlanes(const VoxelGrid& grid, std::vector<Plane>& planes,
                                                const FillParams& p) {
  std::vector<std::uint32_t> fill;
  const double reach = p.max_fill + grid.voxelSize();
  std::vector<std::uint8_t> remove(planes.size(), 0);
  std::size_t support = 0;
  for (std::size_t k = 1; k < planes.size(); ++k)
    if (planes[k].voxels.size() > planes[support].voxels.size()) support = k;
  for (std::size_t s = 0; s < planes.size(); ++s) {
    const Plane& S = planes[s];
    auto accept = [&](const Plane& a, const Plane& b, const Line3& line) {
      // The fill is the smaller piece, lies along the line and faces neither plane's way.
      if (S.voxels.size() >= std::min(a.voxels.size(), b.voxels.size())) return false;
      if (std::abs(S.model.normal.dot(line.dir)) > std::sin(10 * kDeg)) return false;
      if (!nonParallel(S.model, a.model, p.min_plane_angle_deg) ||
          !nonParallel(S.model, b.model, p.min_plane_angle_deg))
        return false;
      return inCorner(grid, S.voxels, a, b, line, reach, p.threshold, p.min_points);
    };
    remove[s] = inSomeCorner(planes, static_cast<int>(s), accept, p) || isStepRamp(grid, planes, s, support, p);
  }
  std::size_t k = 0;
  for (std::size_t s = 0; s < planes.size(); ++s) {
    if (remove[s]) {
      fill.insert(fill.end(), planes[s].voxels.begin(), planes[s].voxels.end());
      continue;
    }
    if (k != s) planes[k] = std::move(planes[s]);
    ++k;
  }
  planes.resize(k);
  return fill;
}

std::vector<std::uint32_t> removeRootFillCylinders(const VoxelGrid& grid, const std::vector<Plane>& planes,
                                                   std::vector<FoundCylinder>& cylinders, const FillParams& p) {
  std::vector<std::uint32_t> fill;
  const double reach = p.max_fill + grid.voxelSize();
  auto isBead = [&](const FoundCylinder& c) {
    if (c.model.radius > p.max_fill) return false;
    auto accept = [&](const Plane& a, const Plane& b, const Line3& line) {
      if (std::abs(c.model.axis.dot(line.dir)) < std::cos(10 * kDeg)) return false;
      if (distanceToLine(c.model.point, line) > reach) return false;
      return inCorner(grid, c.voxels, a, b, line, reach + c.model.radius, p.threshold, p.min_points);
    };
    return inSomeCorner(planes, -1, accept, p);
  };
  std::size_t k = 0;
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    if (isBead(cylinders[i])) {
      fill.insert(fill.end(), cylinders[i].voxels.begin(), cylinders[i].voxels.end());
      continue;
    }
    if (k != i) cylinders[k] = std::move(cylinders[i]);
    ++k;
  }
  cylinders.resize(k);
  for (std::size_t i = 0; i < cylinders.size(); ++i) cylinders[i].id = static_cast<int>(i);
  return fill;
}

double fillMinCount(const VoxelGrid& grid, const std::vector<Plane>& planes) {
  std::vector<float> counts;
  for (const auto& p : planes) {
    const std::size_t stride = std::max<std::size_t>(1, p.voxels.size() / 500);
    for (std::size_t i = 0; i < p.voxels.size(); i += stride)
      counts.push_back(static_cast<float>(grid.count(p.voxels[i])));
  }
  if (counts.empty()) return 1;
  std::nth_element(counts.begin(), counts.begin() + counts.size() / 2, counts.end());
  return std::max(1.0, 0.25 * counts[counts.size() / 2]);
}

void joinThroughFill(const VoxelGrid& grid, const std::vector<std::int16_t>& label, int ia, int ib,
                     const std::vector<Plane>& planes, const Line3& line, double reach, double threshold,
                     double min_count, std::vector<std::uint8_t>& mark, std::vector<double>& ta,
                     std::vector<double>& tb) {
  mark.resize(grid.size(), 0);
  ta.clear();
  tb.clear();
  const Plane& a = planes[ia];
  const Plane& b = planes[ib];
  auto within = [&](std::uint32_t v) { return distanceToLine(grid.centroid(v), line) < reach; };
  auto isFill = [&](std::uint32_t v) {
    if (label[v] >= 0 || grid.count(v) < min_count || !within(v)) return false;
    const Eigen::Vector3d c = grid.centroid(v);
    return a.model.signedDistance(c) > -threshold && b.model.signedDistance(c) > -threshold;
  };
  // From each plane's voxels near the line through fill voxels; the other
  // plane's voxels met on the way are joined. Both directions, so that each
  // side's joined voxels are known.
  std::vector<std::uint32_t> queue;
  auto search = [&](const Plane& from, int to, std::vector<double>& out) {
    queue.clear();
    std::vector<std::uint32_t> hits;
    for (std::uint32_t v : from.voxels)
      if (within(v)) queue.push_back(v);
    for (std::uint32_t v : queue) mark[v] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (auto it = grid.neighboursBegin(queue[q]); it != grid.neighboursEnd(queue[q]); ++it) {
        const std::uint32_t n = *it;
        if (mark[n]) continue;
        if (label[n] == to && within(n)) {
          mark[n] = 1;
          hits.push_back(n);
        } else if (isFill(n)) {
          mark[n] = 1;
          queue.push_back(n);
        }
      }
    for (std::uint32_t v : queue) mark[v] = 0;
    for (std::uint32_t v : hits) {
      mark[v] = 0;
      out.push_back((grid.centroid(v) - line.point).dot(line.dir));
    }
  };
  search(a, ib, tb);
  search(b, ia, ta);
}

}  // namespace seamline::edges

namespace seamline::edges {

namespace {

// The direction in plane `p` across the line, pointing to where p's voxels near it lie.
Eigen::Vector3d intoPlane(const VoxelGrid& grid, const Plane& p, const Line3& line, double reach) {
  Eigen::Vector3d u = p.model.normal.cross(line.dir).normalized();
  double side = 0;
  for (std::uint32_t v : p.voxels) {
    const Eigen::Vector3d r = grid.centroid(v) - line.point;
    if ((r - r.dot(line.dir) * line.dir).norm() < reach) side += r.dot(u);
  }
  return side < 0 ? Eigen::Vector3d(-u) : u;
}

// Per bin: the distance from the root to where the plane's points (within 2 rms
// of it) begin; infinity where it has none within reach.
std::vector<double> faceStarts(const PointCloud& cloud, const Plane& p, const Line3& line, double t0, double bin,
                               int bins, double reach) {
  std::vector<double> start(bins, std::numeric_limits<double>::infinity());
  const double tight = std::max(2 * p.rms, 1e-4);
  for (std::uint32_t i : p.inliers) {
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    if (std::abs(p.model.signedDistance(q)) > tight) continue;
    const Eigen::Vector3d r = q - line.point;
    const double t = r.dot(line.dir);
    const int k = static_cast<int>(std::floor((t - t0) / bin));
    if (k < 0 || k >= bins) continue;
    const double d = (r - t * line.dir).norm();
    if (d < reach) start[k] = std::min(start[k], d);
  }
  return start;
}

// Short runs of true bins (gaps of one bin bridged): the tacks.
int countRuns(const std::vector<std::uint8_t>& on, int max_len) {
  int runs = 0;
  for (std::size_t k = 0; k < on.size();) {
    if (!on[k]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e + 1 < on.size() && (on[e + 1] || (e + 2 < on.size() && on[e + 2]))) ++e;
    runs += static_cast<int>(e - k + 1) <= max_len;
    k = e + 1;
  }
  return runs;
}

}  // namespace

namespace {

// The fill's cross-section, its points off both faces by more than their
// noise: weld metal bulges out of the corner or is flat (a mitre fillet), a
// rolled radius is concave. Measured against the chord between the section's
// two ends (the tenth of its points nearest each face): the mean distance of
// the points from it, positive away from the root, as a share of its length.
// Too few points (the fill never leaves the faces by their noise) is no weld metal.
bool fillBulgesOut(std::vector<Eigen::Vector2d> pts) {
  if (pts.size() < 20) return false;
  auto angle = [](const Eigen::Vector2d& q) { return std::atan2(q.y(), q.x()); };
  std::sort(pts.begin(), pts.end(), [&](const auto& p, const auto& q) { return angle(p) < angle(q); });
  const std::size_t tenth = std::max<std::size_t>(1, pts.size() / 10);
  Eigen::Vector2d e0 = Eigen::Vector2d::Zero(), e1 = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < tenth; ++i) {
    e0 += pts[i];
    e1 += pts[pts.size() - 1 - i];
  }
  e0 /= double(tenth);
  e1 /= double(tenth);
  const Eigen::Vector2d chord = e1 - e0;
  const double len = chord.norm();
  if (len < 1e-6) return false;
  Eigen::Vector2d n(-chord.y(), chord.x());
  n /= len;
  if (n.dot(e0) < 0) n = -n;  // away from the root (the origin)
  double bulge = 0;
  for (const auto& q : pts) bulge += (q - e0).dot(n);
  return bulge / double(pts.size()) > -0.03 * len;
}

}  // namespace

RootMeasure measureRoot(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                        const std::vector<std::int16_t>& label, const Plane& a, const Plane& b, const Line3& line,
                        double t0, double t1, double reach, double floor, double bin, double min_count) {
  RootMeasure m;
  const int bins = std::max(1, static_cast<int>(std::ceil((t1 - t0) / bin)));
  const std::vector<double> sa = faceStarts(cloud, a, line, t0, bin, bins, reach);
  const std::vector<double> sb = faceStarts(cloud, b, line, t0, bin, bins, reach);
  const Eigen::Vector3d ua = intoPlane(grid, a, line, reach);
  const Eigen::Vector3d va = line.dir.cross(ua);  // with ua, a basis across the line
  // Fill voxels beyond the sensor's rounding of a sharp corner, in the corner.
  std::vector<int> fill(bins, 0);
  std::vector<std::pair<int, std::uint32_t>> section;  // bin, voxel
  for (std::uint32_t v = 0; v < grid.size(); ++v) {
    if (label[v] >= 0 || grid.count(v) < min_count) continue;
    const Eigen::Vector3d r = grid.centroid(v) - line.point;
    const double t = r.dot(line.dir);
    const int k = static_cast<int>(std::floor((t - t0) / bin));
    if (k < 0 || k >= bins) continue;
    const Eigen::Vector3d across = r - t * line.dir;
    const double d = across.norm();
    if (d < std::max(floor, 0.75 * grid.voxelSize()) || d > reach) continue;
    if (a.model.signedDistance(grid.centroid(v)) < 0 || b.model.signedDistance(grid.centroid(v)) < 0) continue;
    ++fill[k];
    section.push_back({k, v});
  }
  std::vector<double> legs;
  std::vector<std::uint8_t> weld(bins, 0);
  int seen = 0;
  for (int k = 0; k < bins; ++k) {
    if (!std::isfinite(sa[k]) || !std::isfinite(sb[k])) continue;
    ++seen;
    // The nearer start: the weld metal may hide the farther face near its toe from the sensor.
    const double leg = std::min(sa[k], sb[k]);
    if (leg > floor && fill[k] > 0) {
      weld[k] = 1;
      legs.push_back(leg);
    }
  }
  m.coverage = double(seen) / bins;
  if (legs.empty()) return m;
  // The shape of the fill where it is weld metal by its size, away from the
  // ends of each run (a tack's rounded ends): its full-resolution points.
  std::vector<std::uint8_t> inner(grid.size(), 0);
  bool any = false;
  for (const auto& [k, v] : section) {
    const bool mid = weld[k] && (k == 0 || weld[k - 1]) && (k + 1 == bins || weld[k + 1]);
    inner[v] = mid;
    any = any || mid;
  }
  if (!any)
    for (const auto& [k, v] : section) inner[v] = weld[k];
  std::vector<Eigen::Vector2d> shape;
  const auto& pointVoxel = grid.pointVoxel();
  const double tightA = std::max(2 * a.rms, 1e-4), tightB = std::max(2 * b.rms, 1e-4);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    if (!inner[pointVoxel[i]]) continue;
    const Eigen::Vector3d q = cloud.points[kept[i]].cast<double>();
    if (a.model.signedDistance(q) < tightA || b.model.signedDistance(q) < tightB) continue;
    const Eigen::Vector3d r = q - line.point;
    const Eigen::Vector3d across = r - r.dot(line.dir) * line.dir;
    if (across.norm() < floor) continue;
    shape.emplace_back(across.dot(ua), across.dot(va));
  }
  if (!fillBulgesOut(shape)) return m;
  std::nth_element(legs.begin(), legs.begin() + legs.size() / 2, legs.end());
  m.fitup.weld_metal = legs[legs.size() / 2];
  // Weld metal over most of the seam is a bead (a root pass); short runs are tacks (10-30 mm).
  if (legs.size() * 10 < static_cast<std::size_t>(seen) * 7)
    m.fitup.tacks = countRuns(weld, std::max(1, static_cast<int>(std::ceil(0.05 / bin))));
  return m;
}

}  // namespace seamline::edges
