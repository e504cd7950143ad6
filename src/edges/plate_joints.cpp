#include "edges/plate_joints.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <unordered_map>

#include "core/angles.h"
#include "edges/corners.h"
#include "edges/intersection_lines.h"

namespace seamline::edges {

namespace {

// Coordinates in the plane of `a`: s along the boundary, u across it towards `b`.
struct Frame2 {
  Eigen::Vector3d origin, e1, e2;
  Eigen::Vector2d at(const Eigen::Vector3d& p) const { return {(p - origin).dot(e1), (p - origin).dot(e2)}; }
};

struct Side {
  std::vector<Eigen::Vector2d> a, b;  // boundary voxels of each plate, 2D
};

// The boundary pairs split into straight sides: lines through b's voxels by
// RANSAC (seeded; the band of b's boundary voxels within `reach` of the line,
// the pair's direction across it), the most supported first, each taking its pairs.
std::vector<Side> straightSides(const Side& all, double voxel, double reach) {
  std::vector<Side> sides;
  std::vector<std::uint8_t> taken(all.b.size(), 0);
  std::mt19937 rng(7);
  for (int round = 0; round < 8; ++round) {
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < all.b.size(); ++i)
      if (!taken[i]) free.push_back(i);
    if (free.size() < 8) break;
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    std::vector<std::size_t> best, in;
    for (int h = 0; h < 100; ++h) {
      const Eigen::Vector2d p0 = all.b[free[pick(rng)]], p1 = all.b[free[pick(rng)]];
      if ((p1 - p0).norm() < 2 * voxel) continue;
      const Eigen::Vector2d d = (p1 - p0).normalized(), n(-d.y(), d.x());
      in.clear();
      for (std::size_t i : free) {
        const Eigen::Vector2d across = all.b[i] - all.a[i];
        if (std::abs((all.b[i] - p0).dot(n)) < reach && std::abs(across.normalized().dot(d)) < 0.5) in.push_back(i);
      }
      if (in.size() > best.size()) best = in;
    }
    if (best.size() < 8) break;
    Side side;
    for (std::size_t i : best) {
      taken[i] = 1;
      side.a.push_back(all.a[i]);
      side.b.push_back(all.b[i]);
    }
    sides.push_back(std::move(side));
  }
  return sides;
}

// Boundary voxels: those of b within `reach` (2D) of a's, each with the
// nearest of a's, split into the straight sides of the plates' outlines.
std::vector<Side> boundarySides(const VoxelGrid& grid, const Plane& a, const Plane& b, const Frame2& f, double reach,
                                double max_step) {
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> cells;
  auto cellKey = [](long long cx, long long cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
  };
  auto key = [&](const Eigen::Vector2d& q) {
    return cellKey(static_cast<long long>(std::floor(q.x() / reach)),
                   static_cast<long long>(std::floor(q.y() / reach)));
  };
  // Only the voxels within reach of the other plate's box can be boundary voxels.
  auto box = [&](const Plane& p) {
    Eigen::AlignedBox2d bb;
    for (std::uint32_t v : p.voxels) bb.extend(f.at(grid.centroid(v)));
    bb.min() -= Eigen::Vector2d::Constant(reach);
    bb.max() += Eigen::Vector2d::Constant(reach);
    return bb;
  };
  const Eigen::AlignedBox2d boxA = box(a), boxB = box(b);
  for (std::uint32_t v : a.voxels) {
    const Eigen::Vector2d q = f.at(grid.centroid(v));
    if (boxB.contains(q)) cells[key(q)].push_back(q);
  }
  Side all;  // every boundary pair: b's voxel and the nearest of a's
  for (std::uint32_t v : b.voxels) {
    const Eigen::Vector2d q = f.at(grid.centroid(v));
    if (!boxA.contains(q) || std::abs(a.model.signedDistance(grid.centroid(v))) > max_step) continue;
    const long long cx = static_cast<long long>(std::floor(q.x() / reach)),
                    cy = static_cast<long long>(std::floor(q.y() / reach));
    double best = reach;
    Eigen::Vector2d nearest;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(cellKey(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (const auto& p : it->second)
          if ((p - q).norm() < best) {
            best = (p - q).norm();
            nearest = p;
          }
      }
    if (best >= reach) continue;
    all.b.push_back(q);
    all.a.push_back(nearest);
  }
  return straightSides(all, grid.voxelSize(), reach);
}

// Where a plate's points end along u, going from `start` (inside the plate)
// the way of `sign`: where their density (0.25 mm bins, smoothed over three)
// first falls below half its value in the `band` before `start`. Noise blurs an
// edge symmetrically, so the half-density point stays on it; points of the
// plate's side face (within the threshold of its plane) pile up at the edge and
// do not move it.
double edgeOf(const std::vector<double>& u, double start, double band, double sign) {
  const double bin = 0.00025, span = 0.03;
  const int B = static_cast<int>((band + span) / bin);
  std::vector<double> h(B, 0.0);
  for (double x : u) {
    const double d = sign * (x - start) + band;
    const int k = static_cast<int>(d / bin);
    if (d >= 0 && k < B) h[k] += 1;
  }
  const int inside = std::min(B, static_cast<int>(band / bin));
  if (inside <= 0) return start;
  std::vector<double> plateau;
  plateau.reserve(static_cast<std::size_t>(inside));
  for (int k = 0; k < inside; ++k) plateau.push_back(h[k]);
  std::nth_element(plateau.begin(), plateau.begin() + plateau.size() / 2, plateau.end());
  const double half = 0.5 * plateau[plateau.size() / 2];
  auto smooth = [&](int k) { return (h[std::max(0, k - 1)] + h[k] + h[std::min(B - 1, k + 1)]) / 3.0; };
  for (int k = inside; k < B; ++k) {
    const double c = smooth(k);
    if (c >= half) continue;
    const double prev = smooth(k - 1);
    const double frac = prev > c ? (prev - half) / (prev - c) : 0.5;
    return start + sign * ((k - 1 + 0.5 + frac) * bin - band);
  }
  return start + sign * span;
}

}  // namespace

namespace {

// One side where two plates meet, measured: its frame, the two edges' u and the s-range.
struct Boundary {
  Eigen::Vector2d origin, d, u;   // 2D frame in plane a: s along d, u across from a to b
  double edgeA = 0, edgeB = 0;    // from the plates' top points (butt joints)
  double edgeAs = 0, edgeBs = 0;  // from the points on either side of each plane (laps)
  double s0 = 0, s1 = 0;
};

// One plane's points by voxel, so that a band along a boundary is gathered
// from its voxels, not from all of the plane's inliers. Made for the plates
// that are in a parallel pair, from their own points: an index of every kept
// point (6 bytes a point, 60 MB at 10 M points) was the largest allocation at
// the end of a detection.
struct PlanePoints {
  std::vector<std::uint32_t> start, items;  // voxel v's points (cloud indices): items[start[v] .. start[v + 1])

  PlanePoints(const VoxelGrid& grid, const CompactIndices& kept, const Plane& plane) {
    const auto& pv = grid.pointVoxel();
    // Each inlier's position in `kept` (both ascend): a galloping search from the last.
    std::vector<std::uint32_t> voxel(plane.inliers.size());
    std::size_t j = 0;
    for (std::size_t n = 0; n < plane.inliers.size(); ++n) {
      const std::uint32_t c = plane.inliers[n];
      std::size_t step = 1, hi = j;
      while (hi < kept.size() && kept[hi] < c) {
        j = hi;
        hi += step;
        step *= 2;
      }
      j = static_cast<std::size_t>(
          std::lower_bound(kept.begin() + static_cast<std::ptrdiff_t>(j),
                           kept.begin() + static_cast<std::ptrdiff_t>(std::min(hi + 1, kept.size())), c) -
          kept.begin());
      voxel[n] = j < kept.size() && kept[j] == c ? pv[j] : ~0u;
    }
    start.assign(grid.size() + 1, 0);
    for (std::uint32_t v : voxel)
      if (v != ~0u) ++start[v + 1];
    for (std::size_t v = 0; v < grid.size(); ++v) start[v + 1] += start[v];
    items.resize(start.back());
    std::vector<std::uint32_t> at(start.begin(), start.end() - 1);
    for (std::size_t n = 0; n < voxel.size(); ++n)
      if (voxel[n] != ~0u) items[at[voxel[n]]++] = plane.inliers[n];
  }
};

// A lap's seam across the boundary: the upper plate's edge, from its points on
// either side of its plane. Seen from the lower plate's side, the upper plate's
// edge face pushes both plates' edges over it, the two the opposite ways: when
// they lie within two voxels, their middle.
double lapSeamEdge(const Boundary& bd, bool bUpper, double voxel) {
  if (std::abs(bd.edgeBs - bd.edgeAs) < 2 * voxel) return 0.5 * (bd.edgeAs + bd.edgeBs);
  return bUpper ? bd.edgeBs : bd.edgeAs;
}

// A line's slope fitted to pieces' positions, and its residual.
struct SlopeFit {
  double slope = 0, at0 = 0, sse = 0;
  int n = 0;                                                    // the pieces fitted
  double variance() const { return sse / std::max(1, n - 2); }  // of a piece about the line
};

// The least-squares slope of four pieces' positions (x, y), without the piece
// left out of the three that lie best on a line, when it lies more than
// `tolerance` off that line: a piece whose edge estimate missed (a gap in its
// points, the end of a plate's outline) tilts a line fitted to all four by up
// to 2 deg. (The worst residual of a fit to all four, or of a piece to the line
// of the other three, can point at a good end piece: the bad one levers the
// line.)
SlopeFit robustSlope(const std::array<double, 4>& x, const std::array<double, 4>& y, double tolerance) {
  auto fit = [&](int skip) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 0; k < 4; ++k) {
      if (k == skip) continue;
      n += 1, sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
    }
    SlopeFit f;
    f.n = static_cast<int>(n);
    f.slope = (n * sxy - sx * sy) / std::max(1e-12, n * sxx - sx * sx);
    f.at0 = (sy - f.slope * sx) / n;
    for (int k = 0; k < 4; ++k)
      if (k != skip) f.sse += std::pow(y[k] - (f.at0 + f.slope * x[k]), 2);
    return f;
  };
  int best = 0;
  SlopeFit three = fit(0);
  for (int k = 1; k < 4; ++k) {
    const SlopeFit f = fit(k);
    if (f.sse < three.sse) best = k, three = f;
  }
  if (std::abs(y[best] - (three.at0 + three.slope * x[best])) > tolerance) return three;
  return fit(-1);
}

class PlatePair {
 public:
  PlatePair(const PointCloud& cloud, const VoxelGrid& grid, const std::vector<Plane>& planes, std::size_t ia,
            std::size_t ib, const PlanePoints& points_a, const PlanePoints& points_b, const PlateJointParams& p)
      : cloud_(cloud),
        grid_(grid),
        a_(planes[ia]),
        b_(planes[ib]),
        points_a_(points_a),
        points_b_(points_b),
        p_(p),
        v_(grid.voxelSize()) {
    f_.e1 = (std::abs(a_.model.normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
                .cross(a_.model.normal)
                .normalized();
    f_.e2 = a_.model.normal.cross(f_.e1);
    f_.origin = a_.centroid;
  }
  void add(std::vector<EdgeLine>& out);

 private:
  bool measure(const Side& side, Boundary& bd);
  void edges(Boundary& bd, double sa, double sb) const;
  void refineDirection(Boundary& bd, double sa, double sb) const;
  // The 3D point at (s, u) of the frame on plane p.
  Eigen::Vector3d lift(const Boundary& bd, double s, double u, const Plane& p) const {
    const Eigen::Vector2d q = bd.origin + s * bd.d + u * bd.u;
    const Eigen::Vector3d x = f_.origin + q.x() * f_.e1 + q.y() * f_.e2;
    return x - (p.model.signedDistance(x) / p.model.normal.dot(a_.model.normal)) * a_.model.normal;
  }

  // Cloud indices of plane p's points with s in [s0, s1] (a voxel more) and u in [lo, hi].
  std::vector<std::uint32_t> band(const Plane& p, const Boundary& bd, double lo, double hi) const {
    std::vector<std::uint32_t> out;
    const PlanePoints& points = &p == &a_ ? points_a_ : points_b_;
    for (std::uint32_t v : candidates_) {
      const Eigen::Vector2d q = f_.at(grid_.centroid(v)) - bd.origin;
      const double s = q.dot(bd.d), u = q.dot(bd.u);
      if (s < bd.s0 - v_ || s > bd.s1 + v_ || u < lo - v_ || u > hi + v_) continue;
      for (std::uint32_t k = points.start[v]; k < points.start[v + 1]; ++k) {
        const std::uint32_t c = points.items[k];
        const Eigen::Vector2d r = f_.at(cloud_.points[c].cast<double>()) - bd.origin;
        const double rs = r.dot(bd.d), ru = r.dot(bd.u);
        if (rs >= bd.s0 && rs <= bd.s1 && ru >= lo && ru <= hi) out.push_back(c);
      }
    }
    return out;
  }

  const PointCloud& cloud_;
  const VoxelGrid& grid_;
  const Plane& a_;
  const Plane& b_;
  const PlanePoints& points_a_;
  const PlanePoints& points_b_;
  const PlateJointParams& p_;
  const double v_;
  Frame2 f_;
  std::vector<std::uint32_t> candidates_;  // the voxels around the side being measured
};

// Each plate's edge from its points in the band along the boundary (s within
// [s0, s1]), starting 1.5 voxels inside from the guesses sa and sb.
void PlatePair::edges(Boundary& bd, double sa, double sb) const {
  std::vector<double> ua, ub, uas, ubs;
  const double reach = p_.max_opening + 2 * v_;
  // The plates' own top points: above their plane by under twice its noise. A
  // plate's side face near its edge lies below the plane, within the
  // threshold: its points would thicken the plate into the gap.
  auto top = [](const Plane& p, const Eigen::Vector3d& q) {
    const double r = p.model.signedDistance(q);
    return r >= 0 && r < 2 * p.rms;
  };
  for (std::uint32_t i : band(a_, bd, sa - 4 * v_, sa + reach)) {
    const Eigen::Vector3d p = cloud_.points[i].cast<double>();
    const double u = (f_.at(p) - bd.origin).dot(bd.u);
    if (top(a_, p)) ua.push_back(u);
    if (std::abs(a_.model.signedDistance(p)) < 2 * a_.rms) uas.push_back(u);
  }
  for (std::uint32_t i : band(b_, bd, sb - reach, sb + 4 * v_)) {
    const Eigen::Vector3d p = cloud_.points[i].cast<double>();
    const double u = (f_.at(p) - bd.origin).dot(bd.u);
    if (top(b_, p)) ub.push_back(u);
    if (std::abs(b_.model.signedDistance(p)) < 2 * b_.rms) ubs.push_back(u);
  }
  bd.edgeA = edgeOf(ua, sa - 1.5 * v_, 2 * v_, 1);
  bd.edgeB = edgeOf(ub, sb + 1.5 * v_, 2 * v_, -1);
  bd.edgeAs = edgeOf(uas, sa - 1.5 * v_, 2 * v_, 1);
  bd.edgeBs = edgeOf(ubs, sb + 1.5 * v_, 2 * v_, -1);
}

bool PlatePair::measure(const Side& side, Boundary& bd) {
  if (static_cast<int>(side.a.size()) < p_.min_points || static_cast<int>(side.b.size()) < p_.min_points) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), ma = Eigen::Vector2d::Zero(), mb = Eigen::Vector2d::Zero();
  for (const auto& q : side.a) ma += q;
  for (const auto& q : side.b) mb += q;
  mean = (ma + mb) / double(side.a.size() + side.b.size());
  ma /= double(side.a.size());
  mb /= double(side.b.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const auto* set : {&side.a, &side.b})
    for (const auto& q : *set) C += (q - mean) * (q - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  bd.origin = mean;
  bd.d = es.eigenvectors().col(1);
  bd.u = Eigen::Vector2d(-bd.d.y(), bd.d.x());
  if ((mb - ma).dot(bd.u) < 0) bd.u = -bd.u;
  std::vector<double> s, ua, ub;
  for (const auto& q : side.a) {
    s.push_back((q - mean).dot(bd.d));
    ua.push_back((q - mean).dot(bd.u));
  }
  for (const auto& q : side.b) {
    s.push_back((q - mean).dot(bd.d));
    ub.push_back((q - mean).dot(bd.u));
  }
  std::sort(s.begin(), s.end());
  bd.s0 = s.front();
  bd.s1 = s.back();
  // A side of a plate's outline is seen along its length: at least a voxel of
  // each plate per voxel of it (what is left at an outline's corners is not).
  if (bd.s1 - bd.s0 < p_.min_length || double(std::min(side.a.size(), side.b.size())) * v_ < bd.s1 - bd.s0)
    return false;
  // The voxels' guesses of the edges: the outermost tenth of each side's voxels.
  std::sort(ua.begin(), ua.end());
  std::sort(ub.begin(), ub.end());
  const double sa = ua[ua.size() * 9 / 10], sb = ub[ub.size() / 10];
  // Straight: the boundary voxels lie within 1.5 voxels of their line.
  double off = 0;
  for (double u : ua) off += (u - ua[ua.size() / 2]) * (u - ua[ua.size() / 2]);
  for (double u : ub) off += (u - ub[ub.size() / 2]) * (u - ub[ub.size() / 2]);
  if (off > 2.25 * v_ * v_ * double(ua.size() + ub.size()) * 4) return false;
  // The voxels the bands are gathered from, once for this side.
  const double reach = p_.max_opening + 2 * v_, margin = 3 * p_.max_gap + 2 * v_;
  candidates_.clear();
  for (std::uint32_t v = 0; v < grid_.size(); ++v) {
    const Eigen::Vector2d q = f_.at(grid_.centroid(v)) - mean;
    const double s = q.dot(bd.d), u = q.dot(bd.u);
    if (s > bd.s0 - margin && s < bd.s1 + margin && u > sa - reach - 6 * v_ && u < sb + reach + 6 * v_)
      candidates_.push_back(v);
  }
  refineDirection(bd, sa, sb);
  edges(bd, sa, sb);
  return true;
}

// The boundary's direction refined on four pieces along it, a slope over the
// pieces without one that lies half a voxel off the others' line. A butt's
// piece is the middle two of its four edge estimates (in a short piece one of
// them often misses its edge by half a centimetre). A lap's seam is placed by
// the edges from each plate's points on either side of its plane (add), and
// those are steadier than the top points' (the top holds half the noise band,
// so half the points): each plate's series is fitted alone and the steadier
// one gives the slope. Mixing the four, as butts do, let one plate's misses in
// two pieces tilt a lap by up to 1.9 deg (8 of 180 lap seams over 1 deg).
void PlatePair::refineDirection(Boundary& bd, double sa, double sb) const {
  const double step = a_.model.signedDistance(lift(bd, 0.5 * (bd.s0 + bd.s1), sb, b_));
  const bool lap = std::abs(step) > p_.lap_min_step;
  std::array<double, 4> x{}, middle{}, ya{}, yb{};
  for (int k = 0; k < 4; ++k) {
    Boundary piece = bd;
    piece.s0 = bd.s0 + (bd.s1 - bd.s0) * k / 4;
    piece.s1 = bd.s0 + (bd.s1 - bd.s0) * (k + 1) / 4;
    edges(piece, sa, sb);
    std::array<double, 4> e = {piece.edgeA, piece.edgeB, piece.edgeAs, piece.edgeBs};
    std::sort(e.begin(), e.end());
    x[k] = 0.5 * (piece.s0 + piece.s1);
    middle[k] = 0.5 * (e[1] + e[2]);
    ya[k] = piece.edgeAs;
    yb[k] = piece.edgeBs;
  }
  const double tolerance = 0.5 * v_;
  double slope = 0;
  if (lap) {
    const SlopeFit fa = robustSlope(x, ya, tolerance), fb = robustSlope(x, yb, tolerance);
    slope = fa.variance() < fb.variance() ? fa.slope : fb.slope;
  } else {
    slope = robustSlope(x, middle, tolerance).slope;
  }
  const double turn = std::atan(slope);
  bd.d = Eigen::Rotation2Dd(turn) * bd.d;
  bd.u = Eigen::Rotation2Dd(turn) * bd.u;
}

// Two straight sides of one outline meet at a corner, at the outline's angle.
// A line near-parallel to one of `lines` (within 30 deg) that comes within
// `reach` of it is the rest of that side's boundary voxels (scattered ones,
// a few dozen, that RANSAC strung into a line across it), not a side of its own.
bool besideAnother(const EdgeLine& e, const std::vector<EdgeLine>& lines, std::size_t first, double reach) {
  const Eigen::Vector3d d = (e.p1 - e.p0).normalized();
  for (std::size_t i = first; i < lines.size(); ++i) {
    const EdgeLine& o = lines[i];
    const Eigen::Vector3d od = o.p1 - o.p0;
    if (std::abs(d.dot(od.normalized())) < std::cos(30 * kDeg)) continue;
    for (int k = 0; k <= 8; ++k)
      if (distanceToSegment(e.p0 + (e.p1 - e.p0) * (k / 8.0), o.p0, o.p1) < reach) return true;
  }
  return false;
}

void PlatePair::add(std::vector<EdgeLine>& out) {
  const double reach = p_.max_opening + 2 * v_;
  const std::size_t first = out.size();  // this pair's lines start here
  for (const Side& side : boundarySides(grid_, a_, b_, f_, reach, p_.max_step + 2 * v_)) {
    Boundary bd;
    if (!measure(side, bd)) continue;
    const double gap = bd.edgeB - bd.edgeA;
    // At a lap the lower plate's points stop at the upper plate's shadow when
    // the sensor looks over the upper plate's edge: a plate thickness wide
    // for sight lines 45 deg off the plates' normal. That much more is no gap.
    const double rise = std::abs(a_.model.signedDistance(lift(bd, 0.5 * (bd.s0 + bd.s1), bd.edgeB, b_)));
    if (gap > p_.max_opening + (rise > p_.lap_min_step ? rise : 0.0) || gap < -2 * v_) continue;
    // Along the seam: where both plates have points at their edges.
    std::vector<double> sa, sb;
    auto along = [&](const Plane& p, double edge, double sign, std::vector<double>& t) {
      Boundary wide = bd;
      wide.s0 -= 3 * p_.max_gap;
      wide.s1 += 3 * p_.max_gap;
      const double lo = sign > 0 ? edge - 2 * v_ : edge, hi = sign > 0 ? edge : edge + 2 * v_;
      for (std::uint32_t i : band(p, wide, lo, hi))
        t.push_back((f_.at(cloud_.points[i].cast<double>()) - bd.origin).dot(bd.d));
    };
    along(a_, bd.edgeA, 1, sa);
    along(b_, bd.edgeB, -1, sb);
    Interval best;
    for (const Interval& r :
         overlapRuns(denseRunsOf(sa, p_.max_gap, 0.002), denseRunsOf(sb, p_.max_gap, 0.002), p_.min_length))
      if (r.length() > best.length()) best = r;
    if (best.length() < p_.min_length) continue;
    const double sm = 0.5 * (best.t0 + best.t1);
    const double step = a_.model.signedDistance(lift(bd, sm, bd.edgeB, b_));
    if (std::abs(step) > p_.max_step) continue;
    EdgeLine e;
    e.planes = {a_.id, b_.id};
    e.angle_deg = std::acos(std::clamp(a_.model.normal.dot(b_.model.normal), -1.0, 1.0)) / kDeg;
    e.concave = true;
    e.support = static_cast<int>(std::min(side.a.size(), side.b.size()));
    if (std::abs(step) > p_.lap_min_step) {
      // The upper plate's edge, down on the lower plate.
      const bool bUpper = step > 0;
      const Plane& lower = bUpper ? a_ : b_;
      const double edge = lapSeamEdge(bd, bUpper, v_);
      e.joint = JointKind::Lap;
      e.p0 = lift(bd, best.t0, edge, lower);
      e.p1 = lift(bd, best.t1, edge, lower);
    } else {
      // The shadow's allowance above is a lap's: measured where the seam runs,
      // this is a butt joint, whose gap is the gap.
      if (gap > p_.max_opening) continue;
      e.joint = JointKind::Butt;
      e.p0 = 0.5 * (lift(bd, best.t0, bd.edgeA, a_) + lift(bd, best.t0, bd.edgeB, b_));
      e.p1 = 0.5 * (lift(bd, best.t1, bd.edgeA, a_) + lift(bd, best.t1, bd.edgeB, b_));
      e.fitup.gap = std::max(0.0, gap);
      e.fitup.high_low = std::abs(step);
    }
    if (besideAnother(e, out, first, reach)) continue;
    out.push_back(e);
  }
}

}  // namespace

std::vector<EdgeLine> findPlateJoints(const PointCloud& cloud, const CompactIndices& kept, const VoxelGrid& grid,
                                      const std::vector<Plane>& planes, const PlateJointParams& p) {
  std::vector<EdgeLine> out;
  const double cosMax = std::cos(p.max_angle_deg * kDeg);
  // The background: a plane three times the area of any other (the table or
  // fixture the parts stand on) is no plate; a part resting on it is no joint.
  std::size_t support = planes.size();
  for (std::size_t i = 0; i < planes.size(); ++i) {
    bool dominates = true;
    for (std::size_t j = 0; j < planes.size(); ++j)
      dominates = dominates && (i == j || planes[i].area >= 3 * planes[j].area);
    if (dominates) support = i;
  }
  // Each plate's points by voxel, made once, for the first pair it is in.
  std::vector<std::unique_ptr<PlanePoints>> points(planes.size());
  auto pointsOf = [&](std::size_t i) -> const PlanePoints& {
    if (!points[i]) points[i] = std::make_unique<PlanePoints>(grid, kept, planes[i]);
    return *points[i];
  };
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      if (i == support || j == support) continue;
      if (planes[i].model.normal.dot(planes[j].model.normal) < cosMax) continue;
      PlatePair pair(cloud, grid, planes, i, j, pointsOf(i), pointsOf(j), p);
      pair.add(out);
    }
  return out;
}

void mergeLapDuplicates(std::vector<EdgeLine>& intersection, std::vector<EdgeLine>& boundary, double distance,
                        double angle_deg) {
  // The boundary line is kept: it is measured on both plates' tops, where the
  // intersection line leans on the edge face, a narrow plane (a plate's
  // thickness) whose fit tilts with the noise.
  const double cosMax = std::cos(angle_deg * kDeg);
  auto duplicates = [&](const EdgeLine& l, const EdgeLine& b) {
    if (!l.concave) return false;
    const Eigen::Vector3d db = (b.p1 - b.p0).normalized(), dl = (l.p1 - l.p0).normalized();
    if (std::abs(dl.dot(db)) < cosMax) return false;
    const Eigen::Vector3d r = 0.5 * (l.p0 + l.p1) - b.p0;
    if ((r - r.dot(db) * db).norm() > distance) return false;
    const double s0 = (l.p0 - b.p0).dot(db), s1 = (l.p1 - b.p0).dot(db);
    const double overlap = std::min(std::max(s0, s1), b.length()) - std::max(std::min(s0, s1), 0.0);
    return overlap >= 0.5 * std::min(l.length(), b.length());
  };
  intersection.erase(std::remove_if(intersection.begin(), intersection.end(),
                                    [&](const EdgeLine& l) {
                                      for (const EdgeLine& b : boundary)
                                        if (duplicates(l, b)) return true;
                                      return false;
                                    }),
                     intersection.end());
}

}  // namespace seamline::edges
