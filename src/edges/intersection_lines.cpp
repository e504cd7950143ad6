#include "edges/intersection_lines.h"

#include "core/angles.h"
#include "edges/root_fill.h"

#include <algorithm>
#include <cmath>

namespace seamline::edges {

namespace {

// Voxels of a plane within `near` of the line, as line parameters.
void nearVoxels(const VoxelGrid& grid, const Plane& p, const Line3& line, double near, std::vector<double>& t) {
  t.clear();
  for (std::uint32_t v : p.voxels) {
    const Eigen::Vector3d r = grid.centroid(v) - line.point;
    const double s = r.dot(line.dir);
    if ((r - s * line.dir).squaredNorm() < near * near) t.push_back(s);
  }
}

// Full-resolution points of a plane within `near` of the line and with t in [lo, hi].
void nearPoints(const PointCloud& cloud, const Plane& p, const Line3& line, double near, double lo, double hi,
                std::vector<double>& t) {
  t.clear();
  for (std::uint32_t i : p.inliers) {
    const Eigen::Vector3d r = cloud.points[i].cast<double>() - line.point;
    const double s = r.dot(line.dir);
    if (s < lo || s > hi) continue;
    if ((r - s * line.dir).squaredNorm() < near * near) t.push_back(s);
  }
}

// Step 9 with the plane limits only: the part of the line inside both boxes.
bool clipToBoxes(const Line3& line, const Plane& a, const Plane& b, double margin, Interval& out) {
  const Eigen::Vector3d lo = a.min.cwiseMax(b.min) - Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d hi = a.max.cwiseMin(b.max) + Eigen::Vector3d::Constant(margin);
  double t0 = -1e9, t1 = 1e9;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(line.dir[k]) < 1e-12) {
      if (line.point[k] < lo[k] || line.point[k] > hi[k]) return false;
      continue;
    }
    double u0 = (lo[k] - line.point[k]) / line.dir[k], u1 = (hi[k] - line.point[k]) / line.dir[k];
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0);
    t1 = std::min(t1, u1);
  }
  if (t0 >= t1) return false;
  out = Interval{t0, t1, 0};
  return true;
}

}  // namespace

bool intersectPlanes(const PlaneModel& a, const PlaneModel& b, Line3& out) {
  const Eigen::Vector3d u = a.normal.cross(b.normal);
  const double u2 = u.squaredNorm();
  if (u2 < 1e-10) return false;
  // The point on both planes nearest the origin (the same line PCL's
  // planeWithPlaneIntersection gives).
  const double h1 = -a.d, h2 = -b.d;
  out.point = (h1 * b.normal.cross(u) + h2 * u.cross(a.normal)) / u2;
  out.dir = u / std::sqrt(u2);
  return true;
}

std::vector<Interval> runsOf(std::vector<double> t, double max_gap) {
  std::vector<Interval> runs;
  if (t.empty()) return runs;
  std::sort(t.begin(), t.end());
  Interval cur{t[0], t[0], 1};
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] - cur.t1 > max_gap) {
      runs.push_back(cur);
      cur = Interval{t[i], t[i], 0};
    }
    cur.t1 = t[i];
    ++cur.count;
  }
  runs.push_back(cur);
  return runs;
}

std::vector<Interval> denseRunsOf(std::vector<double> t, double max_gap, double bin) {
  std::sort(t.begin(), t.end());
  std::vector<Interval> runs = runsOf(t, max_gap);
  std::size_t first = 0;
  for (Interval& r : runs) {
    const std::size_t last = first + static_cast<std::size_t>(r.count);
    const int bins = std::max(1, static_cast<int>(std::ceil((r.t1 - r.t0) / bin)));
    std::vector<int> hist(bins, 0);
    for (std::size_t k = first; k < last; ++k) ++hist[std::min(bins - 1, static_cast<int>((t[k] - r.t0) / bin))];
    std::nth_element(hist.begin(), hist.begin() + bins / 2, hist.end());
    // Drop, at each end, as many values as the run's typical density puts in
    // 0.6 bin: a few stragglers (flying pixels come in small clusters) go, and a
    // true end moves by little more than that.
    const auto drop = static_cast<std::size_t>(std::lround(0.6 * hist[bins / 2]));
    if (last - first > 2 * drop + 1) {
      r.t0 = t[first + drop];
      r.t1 = t[last - 1 - drop];
    }
    first = last;
  }
  return runs;
}

std::vector<Interval> overlapRuns(const std::vector<Interval>& a, const std::vector<Interval>& b, double min_length) {
  std::vector<Interval> out;
  for (const auto& x : a)
    for (const auto& y : b) {
      const double t0 = std::max(x.t0, y.t0), t1 = std::min(x.t1, y.t1);
      if (t1 - t0 >= min_length) out.push_back(Interval{t0, t1, std::min(x.count, y.count)});
    }
  return out;
}

bool kfAdjacent(const Plane& a, const Plane& b, double kf) {
  const Eigen::Vector3d ea = a.max - a.min, eb = b.max - b.min;
  const Eigen::Vector3d dc = (a.centroid - b.centroid).cwiseAbs();
  for (int k = 0; k < 3; ++k)
    if (dc[k] > kf * (ea[k] + eb[k])) return false;
  return true;
}

namespace {

// The line stage of one run: what every pair of planes reads.
class PairLines {
 public:
  PairLines(const PointCloud& cloud, const VoxelGrid& grid, const std::vector<Plane>& planes,
            const AdjacencyParams& adj, const LineParams& lp, const LineContext* ctx)
      : cloud_(cloud), grid_(grid), planes_(planes), adj_(adj), lp_(lp), ctx_(ctx) {
    if (ctx && ctx->max_fill > adj.near_distance && ctx->kept) {
      label_ = voxelLabels(grid, planes);
      minCount_ = fillMinCount(grid, planes);
      reach_ = ctx->max_fill;
    }
  }
  void add(std::size_t i, std::size_t j, std::vector<EdgeLine>& lines);

 private:
  // The seam candidates of the pair along `line`: where both planes have voxels
  // near it (or joined to it through fill), refined by the full-resolution points.
  std::vector<Interval> pointSegments(const Plane& a, const Plane& b, int ia, int ib, const Line3& line, bool& bridged);
  Interval refine(const Plane& a, const Plane& b, const Line3& line, const Interval& coarse, double radius);
  // Concave when each plane's voxels near the line lie in front of the other plane
  // (with captures, only those whose sensor sees the other plane's free side).
  Eigen::Vector3d nearMeanSeen(const Plane& p, const Plane& other, const Line3& line, double radius, double t0,
                               double t1, int& count) const;

  const PointCloud& cloud_;
  const VoxelGrid& grid_;
  const std::vector<Plane>& planes_;
  const AdjacencyParams& adj_;
  const LineParams& lp_;
  const LineContext* ctx_;
  std::vector<std::int16_t> label_;
  std::vector<std::uint8_t> mark_;
  double minCount_ = 1, reach_ = 0, bridgeRadius_ = 0;
  std::vector<double> ta_, tb_, ja_, jb_;
};

Interval PairLines::refine(const Plane& a, const Plane& b, const Line3& line, const Interval& coarse, double radius) {
  // Endpoints from the full-resolution points near the coarse segment.
  const double lo = coarse.t0 - 3 * lp_.max_gap, hi = coarse.t1 + 3 * lp_.max_gap;
  nearPoints(cloud_, a, line, radius, lo, hi, ta_);
  nearPoints(cloud_, b, line, radius, lo, hi, tb_);
  Interval bestFine = coarse;
  double bestCover = 0;
  const double bin = 0.002;
  for (const Interval& f :
       overlapRuns(denseRunsOf(ta_, lp_.max_gap, bin), denseRunsOf(tb_, lp_.max_gap, bin), lp_.min_length)) {
    const double cover = std::min(f.t1, coarse.t1) - std::max(f.t0, coarse.t0);
    if (cover > bestCover) {
      bestCover = cover;
      bestFine = Interval{f.t0, f.t1, coarse.count};
    }
  }
  return bestFine;
}

std::vector<Interval> PairLines::pointSegments(const Plane& a, const Plane& b, int ia, int ib, const Line3& line,
                                               bool& bridged) {
  std::vector<Interval> segments;
  const double near = adj_.near_distance;
  nearVoxels(grid_, a, line, near, ta_);
  nearVoxels(grid_, b, line, near, tb_);
  bridged = false;
  double radius = near;
  if (reach_ > 0) {
    // Beyond near_distance only through fill: weld metal, a radius, smeared pixels.
    joinThroughFill(grid_, label_, ia, ib, planes_, line, reach_, ctx_->threshold, minCount_, mark_, ja_, jb_);
    // Where each face's joined voxels begin: the points out to there (and two
    // voxels more) trim the seam.
    auto start = [&](const Plane& p, std::vector<double>& t) {
      std::vector<double> d;
      for (std::uint32_t v : p.voxels) {
        const Eigen::Vector3d r = grid_.centroid(v) - line.point;
        const double s = r.dot(line.dir);
        const double dd = (r - s * line.dir).norm();
        if (dd < reach_) d.push_back(dd);
      }
      if (d.size() < 10 || t.empty()) return 0.0;
      std::nth_element(d.begin(), d.begin() + d.size() / 10, d.end());
      return d[d.size() / 10];
    };
    const std::size_t na = ta_.size(), nb = tb_.size();
    if (!ja_.empty() && !jb_.empty())
      radius = std::min(reach_,
                        std::max({near, start(a, ja_) + 2 * grid_.voxelSize(), start(b, jb_) + 2 * grid_.voxelSize()}));
    ta_.insert(ta_.end(), ja_.begin(), ja_.end());
    tb_.insert(tb_.end(), jb_.begin(), jb_.end());
    bridged = radius > near || static_cast<int>(na) < adj_.min_points || static_cast<int>(nb) < adj_.min_points;
    if (bridged) radius = std::max(radius, near);
  }
  if (static_cast<int>(ta_.size()) < adj_.min_points || static_cast<int>(tb_.size()) < adj_.min_points) return segments;
  bridgeRadius_ = radius;
  for (const Interval& coarse : overlapRuns(runsOf(ta_, lp_.max_gap), runsOf(tb_, lp_.max_gap), lp_.min_length)) {
    if (coarse.count < adj_.min_points) continue;
    segments.push_back(refine(a, b, line, coarse, radius));
  }
  return segments;
}

Eigen::Vector3d PairLines::nearMeanSeen(const Plane& p, const Plane& other, const Line3& line, double radius, double t0,
                                        double t1, int& count) const {
  const bool byView = ctx_ && ctx_->sensors && grid_.splitByView();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  count = 0;
  for (std::uint32_t v : p.voxels) {
    const Eigen::Vector3d r = grid_.centroid(v) - line.point;
    const double s = r.dot(line.dir);
    if (s < t0 || s > t1 || (r - s * line.dir).squaredNorm() >= radius * radius) continue;
    if (byView && other.model.signedDistance((*ctx_->sensors)[grid_.view(v)]) <= 0) continue;
    sum += grid_.centroid(v);
    ++count;
  }
  return count ? Eigen::Vector3d(sum / count) : line.point;
}

void PairLines::add(std::size_t i, std::size_t j, std::vector<EdgeLine>& lines) {
  const Plane& a = planes_[i];
  const Plane& b = planes_[j];
  const double minAngle = lp_.min_plane_angle_deg * kDeg;
  const double cosang = std::clamp(a.model.normal.dot(b.model.normal), -1.0, 1.0);
  const double angle = std::acos(cosang);
  if (angle < minAngle || angle > M_PI - minAngle) return;
  Line3 line;
  if (!intersectPlanes(a.model, b.model, line)) return;
  const bool usePoints = adj_.method != AdjacencyMethod::Kf;
  const bool useKf = adj_.method != AdjacencyMethod::Points;
  const bool kf = useKf && kfAdjacent(a, b, adj_.kf);

  std::vector<Interval> segments;
  bool bridged = false;
  if (usePoints && (adj_.method != AdjacencyMethod::All || kf))
    segments = pointSegments(a, b, static_cast<int>(i), static_cast<int>(j), line, bridged);
  if (segments.empty() && kf && adj_.method != AdjacencyMethod::All) {
    Interval box;
    if (clipToBoxes(line, a, b, adj_.near_distance, box) && box.length() >= lp_.min_length) segments.push_back(box);
  }

  // Pieces of one pair that overlap or nearly touch are one seam.
  std::sort(segments.begin(), segments.end(), [](const Interval& x, const Interval& y) { return x.t0 < y.t0; });
  std::vector<Interval> joined;
  for (const Interval& s : segments) {
    if (!joined.empty() && s.t0 <= joined.back().t1 + lp_.max_gap) {
      joined.back().t1 = std::max(joined.back().t1, s.t1);
      joined.back().count += s.count;
    } else {
      joined.push_back(s);
    }
  }
  const double radius = bridged ? bridgeRadius_ : adj_.near_distance;
  for (const Interval& s : joined) {
    EdgeLine e;
    e.p0 = line.point + s.t0 * line.dir;
    e.p1 = line.point + s.t1 * line.dir;
    e.planes = {a.id, b.id};
    e.angle_deg = angle / kDeg;
    int na = 0, nb = 0;
    const Eigen::Vector3d ma = nearMeanSeen(a, b, line, radius, s.t0, s.t1, na);
    const Eigen::Vector3d mb = nearMeanSeen(b, a, line, radius, s.t0, s.t1, nb);
    e.concave = na > 0 && nb > 0 && a.model.signedDistance(mb) > 0 && b.model.signedDistance(ma) > 0;
    e.support = std::min(na, nb);
    if (reach_ > 0 && e.concave) {
      const RootMeasure m = measureRoot(cloud_, *ctx_->kept, grid_, label_, a, b, line, s.t0, s.t1, reach_, ctx_->floor,
                                        ctx_->bin, minCount_);
      e.fitup = m.fitup;
      e.coverage = m.coverage;
    }
    lines.push_back(e);
  }
}

}  // namespace

std::vector<EdgeLine> findLines(const PointCloud& cloud, const VoxelGrid& grid, const std::vector<Plane>& planes,
                                const AdjacencyParams& adj, const LineParams& lp, Progress* progress,
                                const LineContext* context) {
  std::vector<EdgeLine> lines;
  PairLines pairs(cloud, grid, planes, adj, lp, context);
  const std::size_t P = planes.size();
  for (std::size_t i = 0; i < P; ++i) {
    checkCancelled(progress);
    for (std::size_t j = i + 1; j < P; ++j) pairs.add(i, j, lines);
    reportProgress(progress, double(i + 1) / double(P), "lines");
  }
  return lines;
}

std::vector<EdgeLine> suppressDuplicateLines(std::vector<EdgeLine> lines, const LineParams& p,
                                             const std::vector<Plane>* planes) {
  auto normalOf = [&](int id) -> const Eigen::Vector3d* {
    if (!planes) return nullptr;
    for (const auto& pl : *planes)
      if (pl.id == id) return &pl.model.normal;
    return nullptr;
  };
  // Each plane of one line faces the way of a plane of the other.
  auto sameSurfaces = [&](const EdgeLine& a, const EdgeLine& b) {
    if (!planes) return true;
    for (int i : a.planes) {
      const Eigen::Vector3d* ni = normalOf(i);
      bool matched = false;
      for (int j : b.planes) {
        const Eigen::Vector3d* nj = normalOf(j);
        matched = matched || i == j || (ni && nj && ni->dot(*nj) > std::cos(20 * kDeg));
      }
      if (!matched) return false;
    }
    return true;
  };
  std::stable_sort(lines.begin(), lines.end(), [](const EdgeLine& a, const EdgeLine& b) {
    return a.support != b.support ? a.support > b.support : a.length() > b.length();
  });
  const double cosMax = std::cos(p.duplicate_angle_deg * kDeg);
  std::vector<EdgeLine> kept;
  for (const auto& l : lines) {
    bool duplicate = false;
    const Eigen::Vector3d dl = (l.p1 - l.p0).normalized();
    const bool plateJoint = l.joint == JointKind::Butt || l.joint == JointKind::Lap;
    for (const auto& k : kept) {
      const Eigen::Vector3d dk = (k.p1 - k.p0).normalized();
      // Two pieces of one plate pair's butt or lap seam lying over each other are
      // one root whatever their angle: their boundaries give one seam.
      const bool onePair = plateJoint && std::minmax(l.planes[0], l.planes[1]) == std::minmax(k.planes[0], k.planes[1]);
      if (!onePair && std::abs(dl.dot(dk)) < cosMax) continue;
      // A butt or lap seam (parallel plates) and an intersection line are not slices of one seam.
      if (plateJoint != (k.joint == JointKind::Butt || k.joint == JointKind::Lap)) continue;
      if (!sameSurfaces(l, k)) continue;
      auto distToLine = [&](const Eigen::Vector3d& q) {
        const Eigen::Vector3d r = q - k.p0;
        return (r - r.dot(dk) * dk).norm();
      };
      if (distToLine(l.p0) > p.duplicate_distance || distToLine(l.p1) > p.duplicate_distance) continue;
      double s0 = (l.p0 - k.p0).dot(dk), s1 = (l.p1 - k.p0).dot(dk);
      if (s0 > s1) std::swap(s0, s1);
      const double overlap = std::min(s1, k.length()) - std::max(s0, 0.0);
      if (overlap > 0.5 * std::min(l.length(), k.length())) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) kept.push_back(l);
  }
  return kept;
}

}  // namespace seamline::edges
