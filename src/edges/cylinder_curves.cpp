#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "edges/cylinders.h"
#include "edges/plane_model.h"

// The curves where a found cylinder meets a plane (findCurves): apart from the
// cylinder detection in cylinders.cpp, which they only read the results of.

namespace seamline::edges {

namespace {

// Where a cylinder meets a plane: the axis meets the plane at `center`; a point
// of the cylinder's circle at angle phi goes along the axis onto the plane.
struct Meeting {
  const CylinderModel& m;
  const PlaneModel& plane;
  Eigen::Vector3d e1, e2;  // across the axis (basis)
  Eigen::Vector3d center;
  double na = 1;         // the plane's normal . the axis
  double perimeter = 0;  // of the curve on the plane
  int N = 12;            // bins around the axis

  Eigen::Vector3d at(double phi, Eigen::Vector3d* tangent) const {
    const Eigen::Vector3d radial = std::cos(phi) * e1 + std::sin(phi) * e2;
    const Eigen::Vector3d q = center + m.radius * radial;
    if (tangent) {
      const Eigen::Vector3d dq = m.radius * (-std::sin(phi) * e1 + std::cos(phi) * e2);
      *tangent = (dq - (plane.normal.dot(dq) / na) * m.axis).normalized();
    }
    return Eigen::Vector3d(q - (plane.signedDistance(q) / na) * m.axis);
  }
  int binOf(const Eigen::Vector3d& c) const {
    const Eigen::Vector3d r = c - m.point;
    double phi = std::atan2(r.dot(e2), r.dot(e1));
    if (phi < 0) phi += 2 * M_PI;
    return std::min(N - 1, static_cast<int>(phi / (2 * M_PI) * N));
  }
};

// The bins where both the plane's and the cylinder's voxels lie near the curve;
// supported gets their number.
std::vector<std::uint8_t> supportedBins(const VoxelGrid& grid, const Meeting& mt, const Plane& pl,
                                        const FoundCylinder& cyl, double near, double thr, int& supported) {
  const int N = mt.N;
  std::vector<int> planeHits(N, 0), cylHits(N, 0);
  for (std::uint32_t v : pl.voxels) {
    const Eigen::Vector3d c = grid.centroid(v);
    if (mt.m.surfaceDistance(c) < -thr || mt.m.surfaceDistance(c) > near) continue;
    const int b = mt.binOf(c);
    if ((mt.at((b + 0.5) * 2 * M_PI / N, nullptr) - c).norm() < near) ++planeHits[b];
  }
  for (std::uint32_t v : cyl.voxels) {
    const Eigen::Vector3d c = grid.centroid(v);
    if (std::abs(pl.model.signedDistance(c)) > near) continue;
    const int b = mt.binOf(c);
    if ((mt.at((b + 0.5) * 2 * M_PI / N, nullptr) - c).norm() < near) ++cylHits[b];
  }
  std::vector<std::uint8_t> ok(N);
  supported = 0;
  for (int b = 0; b < N; ++b) supported += ok[b] = planeHits[b] > 0 && cylHits[b] > 0;
  return ok;
}

// Runs of supported bins around the circle, bridging gaps up to `bridge` bins:
// [first, last] bins, last may pass N (wraps).
std::vector<std::pair<int, int>> supportedRuns(const std::vector<std::uint8_t>& ok, int supported, int bridge) {
  const int N = static_cast<int>(ok.size());
  std::vector<std::pair<int, int>> runs;
  if (supported == N) {
    runs.push_back({0, N - 1});
    return runs;
  }
  int start = 0;
  while (ok[start]) start = (start + 1) % N;  // begin just after a gap
  int b = start, first = -1, last = -1, gap = 0;
  for (int k = 0; k < N; ++k, b = (b + 1) % N) {
    const int u = start + k;
    if (ok[b]) {
      if (first < 0)
        first = u;
      else if (gap > bridge) {
        runs.push_back({first, last});
        first = u;
      }
      last = u;
      gap = 0;
    } else if (first >= 0) {
      ++gap;
    }
  }
  if (first >= 0) runs.push_back({first, last});
  return runs;
}

// The curve over bins first .. last (all N when closed), sampled at the bins' edges.
EdgeCurve curveOver(const Meeting& mt, const Plane& pl, const FoundCylinder& cyl, const Eigen::Vector3d& cylMean,
                    int first, int last, bool closed) {
  const int N = mt.N;
  EdgeCurve curve;
  curve.kind = std::abs(mt.na) > std::cos(2 * kDeg) ? "circle" : "ellipse";
  curve.center = mt.center;
  curve.axis = mt.m.axis;
  curve.radius = mt.m.radius;
  curve.plane = pl.id;
  curve.cylinder = cyl.id;
  curve.concave = pl.model.signedDistance(cylMean) > 0;
  const int count = closed ? N + 1 : last - first + 2;  // bin edges from first to last + 1
  for (int k = 0; k < count; ++k) {
    const double phi = (first + k) * 2 * M_PI / N;
    OrientedPoint cp;
    cp.position = mt.at(phi, &cp.tangent);
    const Eigen::Vector3d radial = std::cos(phi) * mt.e1 + std::sin(phi) * mt.e2;
    cp.normal = (pl.model.normal + radial).normalized();
    // Exactly orthogonal to the tangent (both lie across it up to rounding).
    cp.normal = (cp.normal - cp.normal.dot(cp.tangent) * cp.tangent).normalized();
    curve.points.push_back(cp);
  }
  return curve;
}

}  // namespace

double EdgeCurve::length() const {
  double s = 0;
  for (std::size_t i = 1; i < points.size(); ++i) s += (points[i].position - points[i - 1].position).norm();
  return s;
}

std::vector<EdgeCurve> findCurves(const VoxelGrid& grid, const std::vector<Plane>& planes,
                                  const std::vector<FoundCylinder>& cylinders, double step, double near, double max_gap,
                                  double min_length, double thr) {
  std::vector<EdgeCurve> curves;
  for (const auto& cyl : cylinders) {
    const CylinderModel& m = cyl.model;
    Eigen::Vector3d e1, e2;
    unitBasis(m.axis, e1, e2);
    const Eigen::Vector3d cylMean = grid.meanCentroid(cyl.voxels);
    for (const auto& pl : planes) {
      const double na = pl.model.normal.dot(m.axis);
      if (std::abs(na) < std::cos(60 * kDeg)) continue;  // the pipe lies along the plane: no closed seam
      Meeting mt{m, pl.model, e1, e2, m.point - (pl.model.signedDistance(m.point) / na) * m.axis, na, 0, 0};
      mt.perimeter = 2 * M_PI * m.radius / std::abs(na);
      mt.N = std::max(12, static_cast<int>(std::ceil(mt.perimeter / step)));
      int supported = 0;
      const std::vector<std::uint8_t> ok = supportedBins(grid, mt, pl, cyl, near, thr, supported);
      if (supported == 0) continue;
      const int bridge = static_cast<int>(std::floor(max_gap / (mt.perimeter / mt.N)));
      for (const auto& [first, last] : supportedRuns(ok, supported, bridge)) {
        EdgeCurve curve = curveOver(mt, pl, cyl, cylMean, first, last, supported == mt.N);
        if (curve.length() < min_length) continue;
        curve.id = static_cast<int>(curves.size());
        curves.push_back(std::move(curve));
      }
    }
  }
  return curves;
}

}  // namespace seamline::edges
