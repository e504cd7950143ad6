#include "support/seam_match.h"

#include "seam/color_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace seamline::testing {

namespace {

double lineDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (b - a).normalized();
  const Eigen::Vector3d r = q - a;
  return (r - r.dot(d) * d).norm();
}

bool matches(const sim::TruthEdge& t, const edges::EdgeLine& l, SeamMatch& m) {
  const Eigen::Vector3d dt = (t.p1 - t.p0).normalized();
  const Eigen::Vector3d dl = (l.p1 - l.p0).normalized();
  const double angle = std::acos(std::min(1.0, std::abs(dt.dot(dl)))) * 180.0 / M_PI;
  const double pos = lineDistance(0.5 * (t.p0 + t.p1), l.p0, l.p1);
  if (angle > 5.0 || pos > 0.01) return false;
  // The detected segment must overlap the true one for most of its length.
  double s0 = (l.p0 - t.p0).dot(dt), s1 = (l.p1 - t.p0).dot(dt);
  if (s0 > s1) std::swap(s0, s1);
  const double overlap = std::min(s1, (t.p1 - t.p0).norm()) - std::max(s0, 0.0);
  if (overlap < 0.5 * (t.p1 - t.p0).norm()) return false;
  m.found = true;
  m.angle_deg = angle;
  m.position_mm = pos * 1000;
  const double e0 = std::min((t.p0 - l.p0).norm(), (t.p0 - l.p1).norm());
  const double e1 = std::min((t.p1 - l.p0).norm(), (t.p1 - l.p1).norm());
  m.endpoint_mm = std::max(e0, e1) * 1000;
  return true;
}

}  // namespace

double distanceToPolyline(const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Eigen::Vector3d ab = line[i] - line[i - 1];
    const double t = std::clamp((q - line[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (line[i - 1] + t * ab - q).norm());
  }
  return best;
}

seam::SmoothingSpline thesisSortedSpline(const PointCloud& cloud, const SeamParams& params) {
  const auto mask = seam::colourMask(cloud, params);
  std::vector<std::pair<double, Eigen::Vector3d>> pts;
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k]) pts.emplace_back(cloud.points[k].y(), cloud.points[k].cast<double>());
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> t;
  std::vector<Eigen::Vector3d> q;
  for (const auto& [y, v] : pts) {
    t.push_back(y);
    q.push_back(v);
  }
  return seam::fitSmoothingSpline(t, q, 0.01, 0);
}

SceneScore scoreEdges(const sim::Truth& truth, const std::vector<edges::EdgeLine>& lines, double min_visible) {
  SceneScore score;
  std::vector<bool> used(lines.size(), false);
  for (const auto& t : truth.edges) {
    if (!t.concave) continue;
    const bool counted = t.visible_fraction >= min_visible && (t.p1 - t.p0).norm() >= 0.05;
    SeamMatch best;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (!lines[i].concave) continue;
      SeamMatch m;
      if (matches(t, lines[i], m)) {
        used[i] = true;
        if (!best.found || m.position_mm < best.position_mm) {
          best = m;
          best.line = static_cast<int>(i);
        }
      }
    }
    if (counted && t.seam) score.seams.push_back(best);
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].concave && !used[i]) ++score.extra_concave;
  return score;
}

std::string SceneScore::describe() const {
  std::ostringstream s;
  for (const auto& m : seams) {
    if (!m.found) {
      s << "[seam NOT FOUND] ";
      continue;
    }
    s << "[seam angle " << m.angle_deg << " deg, position " << m.position_mm << " mm, endpoints " << m.endpoint_mm
      << " mm] ";
  }
  s << "extra concave lines: " << extra_concave;
  return s.str();
}

}  // namespace seamline::testing

namespace seamline::testing {

namespace {

bool closeTo(const sim::TruthEdge& t, const edges::EdgeLine& l, SeamMatch& m) {
  if (!matches(t, l, m)) return false;
  return m.angle_deg < 2.0 && m.position_mm < 3.0;
}

}  // namespace

StrictScore scoreSeamsStrictly(const sim::Truth& truth, const std::vector<edges::EdgeLine>& lines, double min_visible) {
  StrictScore score;
  std::vector<bool> used(lines.size(), false);
  for (const auto& t : truth.edges) {
    if (!t.concave) continue;
    const bool counted = t.seam && t.visible_fraction >= min_visible && (t.p1 - t.p0).norm() >= 0.05;
    StrictMatch best;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].joint == JointKind::OutsideCorner) continue;
      SeamMatch m;
      if (!closeTo(t, lines[i], m)) continue;
      used[i] = true;
      ++best.lines_on_it;
      if (!best.geometry.found || m.position_mm < best.geometry.position_mm) {
        best.geometry = m;
        best.geometry.line = static_cast<int>(i);
        best.type_right = lines[i].joint == t.joint;
        best.gap_error_mm = 1000 * std::abs(lines[i].fitup.gap - t.gap);
        best.weld_metal_mm = 1000 * lines[i].fitup.weld_metal;
        best.tacks = lines[i].fitup.tacks;
      }
    }
    if (counted) score.seams.push_back(best);
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].joint != JointKind::OutsideCorner && !used[i]) ++score.extra;
  return score;
}

std::string StrictScore::describe() const {
  std::ostringstream s;
  for (const auto& m : seams) {
    if (!m.geometry.found) {
      s << "[seam NOT FOUND] ";
      continue;
    }
    s << "[angle " << m.geometry.angle_deg << " deg, position " << m.geometry.position_mm << " mm, ends "
      << m.geometry.endpoint_mm << " mm, type " << (m.type_right ? "right" : "WRONG") << ", gap error "
      << m.gap_error_mm << " mm, weld metal " << m.weld_metal_mm << " mm, tacks " << m.tacks << ", " << m.lines_on_it
      << " line(s)] ";
  }
  s << "extra lines: " << extra;
  return s.str();
}

}  // namespace seamline::testing
