#include "seam/seam_pipeline.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/cloud_checks.h"
#include "core/errors.h"
#include "core/grid_key.h"
#include "core/stage_timer.h"
#include "seam/color_mask.h"
#include "seam/path_ordering.h"

namespace seamline::seam {

namespace {

// The unmarked surface points near the path, binned by `radius` so that a path
// point looks at 27 cells and not at every point.
class SurfaceGrid {
 public:
  SurfaceGrid(double radius) : radius_(radius) {}
  void add(const Eigen::Vector3d& q) { cells_[cellKey(q, radius_)].push_back(q); }

  // Unit normal of the surface within the radius of q, towards the viewpoint.
  Eigen::Vector3d normalAt(const Eigen::Vector3d& q, const Eigen::Vector3d& viewpoint) const {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int n = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(cellKey(q, radius_, dx, dy, dz));
          if (it == cells_.end()) continue;
          for (const auto& p : it->second) {
            const Eigen::Vector3d d = p - q;
            if (d.squaredNorm() > radius_ * radius_) continue;
            mean += d;
            outer += d * d.transpose();
            ++n;
          }
        }
    if (n < 6) return (viewpoint - q).normalized();
    mean /= n;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(outer / n - mean * mean.transpose());
    Eigen::Vector3d normal = es.eigenvectors().col(0);
    if (normal.dot(viewpoint - q) < 0) normal = -normal;
    return normal;
  }

 private:
  double radius_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3d>> cells_;
};

// The spline follows the stroke's centroid. Drawn into a groove, the stroke
// covers both flanks and its centroid floats above the root; along a ridge it
// sinks below the apex. In the cross-section at t, the height along the normal
// is fitted as w = a + b |u - mean u| (u across the stroke): a is the vertex
// (the root of a V, the apex of a ridge) and a - mean w the shift to it. A flat
// stroke gives b = 0 and no shift.
double crossSectionVertexShift(const OrderedPoints& ordered, double t, const OrientedPoint& at) {
  constexpr double kHalfSlice = 0.004;  // m along the path
  const auto first = std::lower_bound(ordered.arc.begin(), ordered.arc.end(), t - kHalfSlice) - ordered.arc.begin();
  const auto last = std::upper_bound(ordered.arc.begin(), ordered.arc.end(), t + kHalfSlice) - ordered.arc.begin();
  if (last - first < 12) return 0.0;
  const Eigen::Vector3d across = at.normal.cross(at.tangent);
  std::vector<double> u, w;
  double mu = 0, mw = 0;
  for (auto i = first; i < last; ++i) {
    const Eigen::Vector3d d = ordered.points[i] - at.position;
    u.push_back(d.dot(across));
    w.push_back(d.dot(at.normal));
    mu += u.back();
    mw += w.back();
  }
  const double n = static_cast<double>(u.size());
  mu /= n;
  mw /= n;
  double mx = 0;
  for (double& x : u) {
    x = std::abs(x - mu);
    mx += x;
  }
  mx /= n;
  double sxx = 0, sxw = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    sxx += (u[k] - mx) * (u[k] - mx);
    sxw += (u[k] - mx) * (w[k] - mw);
  }
  if (sxx <= 0) return 0.0;
  const double b = sxw / sxx;
  double rss = 0;
  for (std::size_t k = 0; k < u.size(); ++k) rss += std::pow(w[k] - mw - b * (u[k] - mx), 2);
  // Only a clear V (or ridge) moves the point: b at least 3 standard errors.
  const double se = std::sqrt(rss / std::max(1.0, n - 2) / sxx);
  if (std::abs(b) < 3 * se) return 0.0;
  return mw - b * mx;  // a: the vertex height above the path point
}

}  // namespace

Eigen::Vector4d torchQuaternion(const OrientedPoint& p) {
  Eigen::Matrix3d R;
  R.col(0) = p.tangent;
  R.col(2) = -p.normal;
  R.col(1) = R.col(2).cross(R.col(0));
  const Eigen::Quaterniond q(R);
  return {q.w(), q.x(), q.y(), q.z()};
}

namespace {

// The path samples with their frames: the spline sampled, each point's normal
// from the unmarked surface around it, and the groove/ridge vertex shift.
std::vector<OrientedPoint> pathFrames(const PointCloud& cloud, const SeamParams& p,
                                      const std::vector<std::uint8_t>& mask, const OrderedPoints& ordered,
                                      const SmoothingSpline& spline, double width) {
  double t0 = spline.t0, t1 = spline.t1;
  if (!ordered.closed && t1 - t0 > 4 * width) {  // a loop has no ends
    t0 += 0.5 * width;
    t1 -= 0.5 * width;
  }
  // Samples: N points, or a fixed arc-length step.
  std::vector<double> ts;
  if (p.step > 0) {
    for (double t = t0; t <= t1 + 1e-12; t += p.step) ts.push_back(t);
  } else {
    for (int i = 0; i < p.points; ++i) ts.push_back(t0 + (t1 - t0) * i / (p.points - 1));
  }
  // The unmarked surface near the path, for the normals.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const auto& q : ordered.points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo -= Eigen::Vector3d::Constant(p.normal_radius);
  hi += Eigen::Vector3d::Constant(p.normal_radius);
  SurfaceGrid surface(p.normal_radius);
  const Eigen::Vector3f lof = lo.cast<float>(), hif = hi.cast<float>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& q = cloud.points[i];
    if (mask[i] || !(q.x() >= lof.x() && q.x() <= hif.x() && q.y() >= lof.y() && q.y() <= hif.y() && q.z() >= lof.z() &&
                     q.z() <= hif.z()))
      continue;  // NaN fails every comparison
    surface.add(q.cast<double>());
  }
  const Eigen::Vector3d viewpoint = cloud.sensor_origin.cast<double>();
  std::vector<OrientedPoint> path;
  std::vector<double> shifts;
  for (double t : ts) {
    OrientedPoint pp;
    pp.position = spline.position(t);
    pp.tangent = spline.derivative(t).normalized();
    Eigen::Vector3d n = surface.normalAt(pp.position, viewpoint);
    n -= n.dot(pp.tangent) * pp.tangent;
    pp.normal = n.norm() > 1e-9 ? n.normalized() : Eigen::Vector3d(pp.tangent.unitOrthogonal());
    path.push_back(pp);
    shifts.push_back(crossSectionVertexShift(ordered, t, pp));
  }
  // The groove's depth under the stroke varies slowly: smooth the shifts over
  // about 1 cm of path before moving the points.
  const int half = std::max(
      1, static_cast<int>(std::lround(0.005 / std::max(1e-6, (t1 - t0) / std::max<std::size_t>(1, ts.size() - 1)))));
  for (std::size_t i = 0; i < path.size(); ++i) {
    double sum = 0;
    int n = 0;
    for (int k = -half; k <= half; ++k) {
      const auto j = static_cast<std::ptrdiff_t>(i) + k;
      if (j < 0 || j >= static_cast<std::ptrdiff_t>(shifts.size())) continue;
      sum += shifts[j];
      ++n;
    }
    path[i].position += (sum / n) * path[i].normal;
  }
  return path;
}

// Overall progress per stage.
constexpr double kMaskEnd = 0.15, kBlobsEnd = 0.35, kOrderingEnd = 0.6, kSplineEnd = 0.85;

// A run's times and counts per stage; a stage that is not re-run keeps the
// previous run's time and count.
struct StageLog {
  StageTimer timer;
  std::map<std::string, double> previousMs;
  std::map<std::string, std::size_t> previousCounts;
  std::vector<std::pair<std::string, double>> timings;
  std::vector<std::pair<std::string, std::size_t>> counts;

  explicit StageLog(const SeamResult& r)
      : previousMs(r.timings_ms.begin(), r.timings_ms.end()), previousCounts(r.counts.begin(), r.counts.end()) {}
  void lap(const char* name) { timings.emplace_back(name, timer.lap(name)); }
  void reuse(const char* stage, const char* count) {
    timings.emplace_back(stage, previousMs[stage]);
    counts.emplace_back(count, previousCounts[count]);
  }
};

// What the re-run stages make; moved into the result only when every stage worked.
struct SeamStages {
  std::vector<std::uint8_t> mask;
  std::vector<std::uint32_t> blob;
  std::size_t blobs_found = 0;
  OrderedPoints ordered;
  SmoothingSpline spline;
};

// The marker's colour mask; no marked point at all is an error that says the limits.
std::vector<std::uint8_t> markerMask(const PointCloud& cloud, const SeamParams& p, StageLog& log) {
  std::vector<std::uint8_t> mask = colourMask(cloud, p);
  std::size_t masked = 0;
  for (auto m : mask) masked += m;
  log.counts.emplace_back("colour", masked);
  if (masked == 0)
    throw Error("no point has the marker's colour (" + std::string(enumName(p.color_space)) + " limits hue " +
                std::to_string(p.hue.min) + ":" + std::to_string(p.hue.max) + ", sat " + std::to_string(p.sat.min) +
                ":" + std::to_string(p.sat.max) + ", val " + std::to_string(p.val.min) + ":" +
                std::to_string(p.val.max) + ")");
  return mask;
}

// The hash grids of the later stages key cells by absolute coordinates, 21
// bits per axis: the marked points (and the surface around them) must fit.
void checkMarkedRange(const PointCloud& cloud, const std::vector<std::uint8_t>& mask, const SeamParams& p) {
  std::vector<std::uint32_t> marked;
  for (std::uint32_t i = 0; i < mask.size(); ++i)
    if (mask[i]) marked.push_back(i);
  const double cell = std::min({p.voxel_size, p.link_distance, p.normal_radius});
  checkCellRange(cloud, &marked, Eigen::Vector3d::Zero(), cell,
                 cell == p.voxel_size ? "seam.voxel_size"
                                      : (cell == p.link_distance ? "seam.link_distance" : "seam.normal_radius"));
}

// Commit: moves only, of the stages from `from` on, the path and the log.
void commitStages(SeamStage from, SeamStages& s, std::vector<OrientedPoint>& path, double width, StageLog& log,
                  SeamResult& r) {
  if (from <= SeamStage::Mask) r.mask = std::move(s.mask);
  if (from <= SeamStage::Blobs) {
    r.blob = std::move(s.blob);
    r.blobs_found = s.blobs_found;
  }
  if (from <= SeamStage::Ordering) r.ordered = std::move(s.ordered);
  if (from <= SeamStage::Spline) r.spline = std::move(s.spline);
  r.path = std::move(path);
  r.marker_width = width;
  r.closed = r.ordered.closed;
  r.counts = std::move(log.counts);
  r.timings_ms = std::move(log.timings);
  r.total_ms = 0;
  for (const auto& t : r.timings_ms) r.total_ms += t.second;
  r.complete = true;
}

}  // namespace
void rerunSeamPipeline(const PointCloud& cloud, const SeamParams& p, SeamStage from, SeamResult& r,
                       Progress* progress) {
  if (from == SeamStage::None && r.complete) return;
  if (!r.complete) from = SeamStage::Mask;
  validateSeamParams(p);
  StageLog log(r);
  log.counts.emplace_back("input", cloud.size());

  // Stages write into locals and read from them or from `r`; `r` changes only at the end.
  SeamStages s;
  s.blobs_found = r.blobs_found;
  const std::vector<std::uint8_t>* maskIn = &r.mask;
  if (from <= SeamStage::Mask) {
    Progress::Span span(progress, 0.0, kMaskEnd, "colour mask");
    s.mask = markerMask(cloud, p, log);
    maskIn = &s.mask;
    log.lap("mask");
  } else {
    log.reuse("mask", "colour");
  }
  checkMarkedRange(cloud, *maskIn, p);

  const std::vector<std::uint32_t>* blobIn = &r.blob;
  if (from <= SeamStage::Blobs) {
    Progress::Span span(progress, kMaskEnd, kBlobsEnd, "blobs");
    s.blob = keepBlob(cloud, *maskIn, p, &s.blobs_found);
    log.counts.emplace_back("blob", s.blob.size());
    blobIn = &s.blob;
    log.lap("blobs");
  } else {
    log.reuse("blobs", "blob");
  }

  const OrderedPoints* orderedIn = &r.ordered;
  if (from <= SeamStage::Ordering) {
    Progress::Span span(progress, kBlobsEnd, kOrderingEnd, "ordering");
    s.ordered = orderAlongPath(cloud, *blobIn, p);
    log.counts.emplace_back("ordered", s.ordered.points.size());
    orderedIn = &s.ordered;
    log.lap("ordering");
  } else {
    log.reuse("ordering", "ordered");
  }

  const SmoothingSpline* splineIn = &r.spline;
  if (from <= SeamStage::Spline) {
    Progress::Span span(progress, kOrderingEnd, kSplineEnd, "spline");
    s.spline = fitSmoothingSpline(orderedIn->arc, orderedIn->points, p.knot_spacing, p.smoothing);
    splineIn = &s.spline;
    log.lap("spline");
  } else {
    log.timings.emplace_back("spline", log.previousMs["spline"]);
  }

  Progress::Span span(progress, kSplineEnd, 1.0, "frames");
  // A stroke's marked region runs half its width past the centreline's ends (the
  // pen's round tip). The width follows from the spread across the stroke: a
  // uniform band of width w has w / sqrt(12) of it.
  const double width = std::sqrt(12.0) * splineIn->residual_rms;
  std::vector<OrientedPoint> path = pathFrames(cloud, p, *maskIn, *orderedIn, *splineIn, width);
  log.counts.emplace_back("path", path.size());
  log.lap("frames");
  reportProgress(progress, 1.0, "done");
  commitStages(from, s, path, width, log, r);
}

SeamResult extractSeam(const PointCloud& cloud, const SeamParams& params, Progress* progress) {
  SeamResult r;
  rerunSeamPipeline(cloud, params, SeamStage::Mask, r, progress);
  return r;
}

}  // namespace seamline::seam
