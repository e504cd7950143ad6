#include "edit/line_ops.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"

namespace seamline::edit {

namespace {

constexpr double kMinLength = 1e-4;  // m: shorter is not a line any more

std::string mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", m * 1000);
  return buf;
}

const EditableLine& line(const LineSet& set, int uid) {
  const EditableLine* l = set.find(uid);
  if (!l) throw Error("there is no line " + lineLabel(uid));
  return *l;
}

void requireLength(const EditableLine& l, const char* what) {
  if (!(l.length() >= kMinLength))
    throw Error(std::string(what) + " would leave line " + std::to_string(l.uid) + " shorter than 0.1 mm");
  if (!l.p0.allFinite() || !l.p1.allFinite()) throw Error(std::string(what) + ": the coordinates must be numbers");
}

// Each line once, in the order given.
std::vector<int> unique(const std::vector<int>& uids) {
  std::vector<int> out;
  for (int u : uids)
    if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
  if (out.empty()) throw Error("no line chosen");
  return out;
}

// The edited copy of a line: geometry changed by the operator.
EditableLine moved(const EditableLine& l, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
  EditableLine e = l;
  e.p0 = p0;
  e.p1 = p1;
  e.edited = true;
  return e;
}

Eigen::Vector3d directionOf(const EditableLine& l) { return (l.p1 - l.p0) / l.length(); }

// A hand line that continues a line the operator split or merged.
EditableLine handFrom(const EditableLine& from, int uid, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
  EditableLine h = from;
  h.uid = uid;
  h.source = LineSource::Hand;
  h.origin = from.source == LineSource::Detected ? from.uid : from.origin;
  h.p0 = p0;
  h.p1 = p1;
  h.edited = true;
  h.name.clear();
  return h;
}

}  // namespace

LineEdit translate(const LineSet& set, const std::vector<int>& uids_in, const Eigen::Vector3d& by) {
  if (!by.allFinite()) throw Error("translate: the offset must be numbers");
  const std::vector<int> uids = unique(uids_in);
  LineEdit e(uids.size() == 1 ? "Move line " + std::to_string(uids[0]) + " by " + mm(by.norm())
                              : "Move " + std::to_string(uids.size()) + " lines by " + mm(by.norm()));
  for (int uid : uids) {
    const EditableLine& l = line(set, uid);
    e.change(l, moved(l, l.p0 + by, l.p1 + by));
  }
  return e;
}

LineEdit translateAlong(const LineSet& set, int uid, Axis axis, double distance) {
  const EditableLine& l = line(set, uid);
  requireLength(l, "translate");
  Eigen::Vector3d v = directionOf(l);
  if (axis != Axis::Direction) {
    v = l.normals[axis == Axis::Normal0 ? 0 : 1];
    if (v.norm() < 0.5) throw Error("line " + lineLabel(uid) + " has no plane to move along (drawn by hand)");
    v.normalize();
  }
  return translate(set, {uid}, distance * v);
}

LineEdit rotate(const LineSet& set, const std::vector<int>& uids_in, const Eigen::Vector3d& axis, double angle,
                const Pivot& pivot) {
  const std::vector<int> uids = unique(uids_in);
  if (!(axis.norm() > 1e-12) || !std::isfinite(angle)) throw Error("rotate needs an axis and an angle");
  const Eigen::AngleAxisd r(angle, axis.normalized());
  LineEdit e("Rotate " +
             (uids.size() == 1 ? "line " + std::to_string(uids[0]) : std::to_string(uids.size()) + " lines") + " by " +
             std::to_string(static_cast<int>(std::lround(angle * 180 / M_PI))) + " deg");
  for (int uid : uids) {
    const EditableLine& l = line(set, uid);
    const Eigen::Vector3d c = pivot.kind == Pivot::Kind::Start    ? l.p0
                              : pivot.kind == Pivot::Kind::End    ? l.p1
                              : pivot.kind == Pivot::Kind::Middle ? Eigen::Vector3d(0.5 * (l.p0 + l.p1))
                                                                  : pivot.point;
    e.change(l, moved(l, c + r * (l.p0 - c), c + r * (l.p1 - c)));
  }
  return e;
}

LineEdit setLength(const LineSet& set, int uid, double length, Anchor anchor) {
  const EditableLine& l = line(set, uid);
  requireLength(l, "change length");
  if (!(length >= kMinLength) || !std::isfinite(length)) throw Error("a line must be at least 0.1 mm long");
  const Eigen::Vector3d d = directionOf(l);
  Eigen::Vector3d p0 = l.p0, p1 = l.p1;
  if (anchor == Anchor::Start) {
    p1 = l.p0 + length * d;
  } else if (anchor == Anchor::End) {
    p0 = l.p1 - length * d;
  } else {
    const Eigen::Vector3d m = 0.5 * (l.p0 + l.p1);
    p0 = m - 0.5 * length * d;
    p1 = m + 0.5 * length * d;
  }
  LineEdit e("Length of line " + lineLabel(uid) + " to " + mm(length));
  e.change(l, moved(l, p0, p1));
  return e;
}

LineEdit moveEndpoint(const LineSet& set, int uid, End end, const Eigen::Vector3d& to) {
  const EditableLine& l = line(set, uid);
  const EditableLine m = moved(l, end == End::First ? to : l.p0, end == End::Second ? to : l.p1);
  requireLength(m, "moving the endpoint");
  LineEdit e("Move an end of line " + lineLabel(uid));
  e.change(l, m);
  return e;
}

LineEdit remove(const LineSet& set, const std::vector<int>& uids_in) {
  const std::vector<int> uids = unique(uids_in);
  LineEdit e(uids.size() == 1 ? "Delete line " + std::to_string(uids[0])
                              : "Delete " + std::to_string(uids.size()) + " lines");
  for (int uid : uids) {
    line(set, uid);
    e.remove(set, uid);
  }
  return e;
}

bool closestPoints(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                   const Eigen::Vector3d& b1, Eigen::Vector3d& on_a, Eigen::Vector3d& on_b) {
  const Eigen::Vector3d u = a1 - a0, v = b1 - b0, w = a0 - b0;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), d = u.dot(w), e = v.dot(w);
  const double den = a * c - b * b;
  if (den <= 1e-12 * a * c) return false;
  const double s = (b * e - c * d) / den, t = (a * e - b * d) / den;
  on_a = a0 + s * u;
  on_b = b0 + t * v;
  return true;
}

namespace {

// The line with its endpoint nearer to `target` (a point on its own line) moved there.
EditableLine trimmedTo(const EditableLine& l, const Eigen::Vector3d& target) {
  const bool first = (l.p0 - target).norm() < (l.p1 - target).norm();
  EditableLine t = moved(l, first ? target : l.p0, first ? l.p1 : target);
  requireLength(t, "trimming");
  return t;
}

}  // namespace

LineEdit trimToLine(const LineSet& set, int uid, int other) {
  if (uid == other) throw Error("a line cannot be trimmed to itself");
  const EditableLine& l = line(set, uid);
  const EditableLine& o = line(set, other);
  Eigen::Vector3d onL, onO;
  if (!closestPoints(l.p0, l.p1, o.p0, o.p1, onL, onO))
    throw Error("lines " + lineLabel(uid) + " and " + lineLabel(other) + " are parallel: they do not meet");
  LineEdit e("Trim line " + lineLabel(uid) + " to line " + lineLabel(other));
  e.change(l, trimmedTo(l, onL));
  return e;
}

LineEdit trimBoth(const LineSet& set, int a, int b) {
  if (a == b) throw Error("a line cannot be trimmed to itself");
  const EditableLine& la = line(set, a);
  const EditableLine& lb = line(set, b);
  Eigen::Vector3d onA, onB;
  if (!closestPoints(la.p0, la.p1, lb.p0, lb.p1, onA, onB))
    throw Error("lines " + lineLabel(a) + " and " + lineLabel(b) + " are parallel: they do not meet");
  LineEdit e("Trim lines " + lineLabel(a) + " and " + lineLabel(b) + " to each other");
  e.change(la, trimmedTo(la, onA));
  e.change(lb, trimmedTo(lb, onB));
  return e;
}

LineEdit trimToPlane(const LineSet& set, int uid, const edges::PlaneModel& plane) {
  const EditableLine& l = line(set, uid);
  const double d0 = plane.signedDistance(l.p0), d1 = plane.signedDistance(l.p1);
  if (std::abs(d1 - d0) < 1e-9 * std::max(1.0, std::abs(d0)))
    throw Error("line " + lineLabel(uid) + " is parallel to the plane: it does not cross it");
  const Eigen::Vector3d at = l.p0 + (d0 / (d0 - d1)) * (l.p1 - l.p0);
  LineEdit e("Trim line " + lineLabel(uid) + " to a plane");
  e.change(l, trimmedTo(l, at));
  return e;
}

LineEdit split(const LineSet& set, int uid, const Eigen::Vector3d& at) {
  const EditableLine& l = line(set, uid);
  requireLength(l, "split");
  const Eigen::Vector3d d = directionOf(l);
  const double t = (at - l.p0).dot(d);
  if (!(t >= kMinLength && t <= l.length() - kMinLength))
    throw Error("the split point must lie inside line " + lineLabel(uid));
  const Eigen::Vector3d cut = l.p0 + t * d;
  LineEdit e("Split line " + lineLabel(uid));
  e.remove(set, uid);
  const int first = e.newUid(set);
  e.add(handFrom(l, first, l.p0, cut));
  e.add(handFrom(l, first + 1, cut, l.p1));
  return e;
}

LineEdit merge(const LineSet& set, int a, int b, const MergeLimits& limits) {
  if (a == b) throw Error("a line cannot be merged with itself");
  const EditableLine& la = line(set, a);
  const EditableLine& lb = line(set, b);
  requireLength(la, "merge");
  requireLength(lb, "merge");
  const Eigen::Vector3d da = directionOf(la), db = directionOf(lb);
  if (std::abs(da.dot(db)) < std::cos(limits.max_angle_deg * M_PI / 180.0))
    throw Error("lines " + lineLabel(a) + " and " + lineLabel(b) + " are more than " +
                std::to_string(static_cast<int>(limits.max_angle_deg)) + " deg apart: not one seam");
  auto offLine = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector3d r = q - la.p0;
    return (r - r.dot(da) * da).norm();
  };
  if (offLine(lb.p0) > limits.max_distance || offLine(lb.p1) > limits.max_distance)
    throw Error("lines " + lineLabel(a) + " and " + lineLabel(b) + " are more than " + mm(limits.max_distance) +
                " apart: not one seam");
  // The gap between the two spans along the first line's direction.
  auto along = [&](const Eigen::Vector3d& q) { return (q - la.p0).dot(da); };
  const double a0 = std::min(along(la.p0), along(la.p1)), a1 = std::max(along(la.p0), along(la.p1));
  const double b0 = std::min(along(lb.p0), along(lb.p1)), b1 = std::max(along(lb.p0), along(lb.p1));
  const double gap = std::max({0.0, b0 - a1, a0 - b1});
  if (gap > limits.max_gap)
    throw Error("lines " + lineLabel(a) + " and " + lineLabel(b) + " are " + mm(gap) +
                " apart along the seam (more than " + mm(limits.max_gap) + "): not one seam");
  // The farthest pair of the four endpoints spans the merged line.
  const Eigen::Vector3d ends[4] = {la.p0, la.p1, lb.p0, lb.p1};
  double best = -1;
  Eigen::Vector3d p0 = la.p0, p1 = la.p1;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if ((ends[i] - ends[j]).norm() > best) {
        best = (ends[i] - ends[j]).norm();
        p0 = ends[i];
        p1 = ends[j];
      }
  if ((p1 - p0).dot(da) < 0) std::swap(p0, p1);  // the first line's direction
  LineEdit e("Merge lines " + lineLabel(a) + " and " + lineLabel(b));
  e.remove(set, a);
  e.remove(set, b);
  EditableLine m = handFrom(la, e.newUid(set), p0, p1);
  m.kept = la.kept || lb.kept;
  e.add(m);
  return e;
}

LineEdit addLine(const LineSet& set, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
  EditableLine l;
  l.source = LineSource::Hand;
  l.p0 = l.detected_p0 = p0;
  l.p1 = l.detected_p1 = p1;
  l.kept = true;
  requireLength(l, "a new line");
  LineEdit e("Add a line of " + mm(l.length()));
  l.uid = e.newUid(set);
  e.add(l);
  return e;
}

namespace {

// The nearest of the targets and the other lines' ends to `from`, within `max_distance`.
const Eigen::Vector3d* nearestTarget(const LineSet& set, int uid, const Eigen::Vector3d& from,
                                     const std::vector<Eigen::Vector3d>& targets, double max_distance,
                                     double& distance) {
  const Eigen::Vector3d* best = nullptr;
  distance = max_distance;
  auto consider = [&](const Eigen::Vector3d& q) {
    const double d = (q - from).norm();
    if (d <= distance) {
      distance = d;
      best = &q;
    }
  };
  for (const auto& t : targets) consider(t);
  for (const auto& o : set.lines())
    if (o.uid != uid) {
      consider(o.p0);
      consider(o.p1);
    }
  return best;
}

}  // namespace

LineEdit snapEndpoint(const LineSet& set, int uid, End end, const std::vector<Eigen::Vector3d>& targets,
                      double max_distance) {
  const EditableLine& l = line(set, uid);
  double distance = 0;
  const Eigen::Vector3d* best =
      nearestTarget(set, uid, end == End::First ? l.p0 : l.p1, targets, max_distance, distance);
  if (!best) throw Error("no corner or line end within " + mm(max_distance) + " of that end of line " + lineLabel(uid));
  LineEdit e = moveEndpoint(set, uid, end, *best);
  e.setText("Snap an end of line " + lineLabel(uid) + " (" + mm(distance) + ")");
  return e;
}

LineEdit snapEnds(const LineSet& set, int uid, const std::vector<Eigen::Vector3d>& targets, double max_distance) {
  const EditableLine& l = line(set, uid);
  double d0 = 0, d1 = 0;
  const Eigen::Vector3d* t0 = nearestTarget(set, uid, l.p0, targets, max_distance, d0);
  const Eigen::Vector3d* t1 = nearestTarget(set, uid, l.p1, targets, max_distance, d1);
  if (!t0 && !t1)
    throw Error("no corner or line end within " + mm(max_distance) + " of either end of line " + lineLabel(uid));
  const EditableLine m = moved(l, t0 ? *t0 : l.p0, t1 ? *t1 : l.p1);
  requireLength(m, "snapping");
  LineEdit e("Snap the ends of line " + lineLabel(uid));
  e.change(l, m);
  return e;
}

}  // namespace seamline::edit
