#pragma once
// The operator's tools on a line set (the paper's translate, rotate, change
// length or delete, trim; and split, merge, add, snap). Each builds a LineEdit
// from the current set; applying it is the change, reverting it undoes it
// exactly. Each throws Error with a plain message when it does not apply (an
// unknown line, a zero length, lines that do not meet). Metres and radians.
#include <Eigen/Core>

#include <vector>

#include "edges/plane_model.h"
#include "edit/line_edit.h"

namespace seamline::edit {

enum class End { First, Second };                 // p0, p1
enum class Anchor { Start, End, Middle };         // what a length change keeps in place
enum class Axis { Direction, Normal0, Normal1 };  // the line's own axes

// By a vector (each line the same).
LineEdit translate(const LineSet& set, const std::vector<int>& uids, const Eigen::Vector3d& by);
// Along the line's direction (p0 to p1) or one of its planes' normals.
LineEdit translateAlong(const LineSet& set, int uid, Axis axis, double distance);

struct Pivot {
  enum class Kind { Start, End, Middle, Point } kind = Kind::Middle;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // with Kind::Point
};
// About `axis` (normalized here) through each line's pivot, right-handed.
LineEdit rotate(const LineSet& set, const std::vector<int>& uids, const Eigen::Vector3d& axis, double angle,
                const Pivot& pivot);
LineEdit setLength(const LineSet& set, int uid, double length, Anchor anchor);
LineEdit moveEndpoint(const LineSet& set, int uid, End end, const Eigen::Vector3d& to);
LineEdit remove(const LineSet& set, const std::vector<int>& uids);

// The closest points of the two (infinite) lines; false when they are parallel.
bool closestPoints(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                   const Eigen::Vector3d& b1, Eigen::Vector3d& on_a, Eigen::Vector3d& on_b);
// Trim or extend `uid` to `other`: its endpoint nearer to where the two lines
// come closest moves there (on `uid`'s own line).
LineEdit trimToLine(const LineSet& set, int uid, int other);
// Both lines trimmed or extended to where they come closest (their crossing).
LineEdit trimBoth(const LineSet& set, int a, int b);
// Trim or extend to a plane (of the detection): the nearer endpoint moves to
// where the line crosses it.
LineEdit trimToPlane(const LineSet& set, int uid, const edges::PlaneModel& plane);
// Two lines, [p0, at] and [at, p1], `at` projected onto the line (strictly inside it).
LineEdit split(const LineSet& set, int uid, const Eigen::Vector3d& at);

struct MergeLimits {
  double max_angle_deg = 5.0;   // between the two directions
  double max_distance = 0.005;  // m, of the second line's endpoints from the first's line
  // m, along the direction between the two lines' spans: pieces of one seam cut by
  // a tack weld (10-30 mm) or a short occlusion merge; two seams in a row do not.
  double max_gap = 0.05;
};
// One line over both, from the farthest pair of their endpoints.
LineEdit merge(const LineSet& set, int a, int b, const MergeLimits& limits = {});
// A line drawn by hand between two points.
LineEdit addLine(const LineSet& set, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1);
// The endpoint moves to the nearest of `targets` (corners) or of the other lines'
// endpoints, within `max_distance`.
LineEdit snapEndpoint(const LineSet& set, int uid, End end, const std::vector<Eigen::Vector3d>& targets,
                      double max_distance);

// Both ends snapped at once (one edit); an end with nothing within reach stays.
LineEdit snapEnds(const LineSet& set, int uid, const std::vector<Eigen::Vector3d>& targets, double max_distance);

}  // namespace seamline::edit
