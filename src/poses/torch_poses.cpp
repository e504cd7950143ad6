#include "poses/torch_poses.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/angles.h"
#include "core/errors.h"
#include "poses/rotations.h"

namespace seamline::poses {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Below a micrometre the files' six decimals cannot tell a seam from a point.
constexpr double kMinLength = 1e-6;
// A normal this far from perpendicular to its seam belongs to another seam (a
// line moved by hand without its normals); a torch built from it would be wrong.
constexpr double kMaxNormalTiltDeg = 5.0;
// More poses than this on one seam is a step typed in the wrong unit.
constexpr double kMaxIntervals = 1e6;

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool finite(const Eigen::Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

std::string outputFrame(const std::string& input, const SimilarityTransform* calibration) {
  if (!calibration) return input;
  if (input == "robot")
    throw Error("the seams are already in the robot frame ('# frame: robot'); a calibration would map them twice");
  return "robot";
}

int intervals(double length, double step, const std::string& who) {
  // The tolerance keeps 0.24 m / 0.01 m at 24 intervals despite rounding.
  const double n = std::ceil(length / step - 1e-6);
  if (n > kMaxIntervals)
    throw Error(who + ": a step of " + number(step) + " m gives " + number(n) + " poses on a " + number(length) +
                " m seam; the step is in metres (0.01 = 10 mm)");
  return std::max(1, static_cast<int>(n));
}

void addApproachAndRetreat(SeamPoses& seam, double standoff, double retreat_standoff) {
  const Pose first = seam.poses.front(), last = seam.poses.back();
  Pose approach = first, retreat = last;
  approach.kind = PoseKind::approach;
  retreat.kind = PoseKind::retreat;
  approach.position = first.position - standoff * first.frame().col(2);
  retreat.position = last.position - retreat_standoff * last.frame().col(2);
  seam.poses.insert(seam.poses.begin(), approach);
  seam.poses.push_back(retreat);
}

void requireUniqueIds(const std::vector<SeamPoses>& seams) {
  std::set<int> ids;
  for (const SeamPoses& s : seams) {
    if (s.id < 0)
      throw Error("seam id " + std::to_string(s.id) +
                  " is negative; robot programs name procedures by id, use ids >= 0");
    if (!ids.insert(s.id).second)
      throw Error("two seams have the id " + std::to_string(s.id) + "; robot programs name procedures by id");
  }
}

}  // namespace

void validatePoseOptions(const PoseOptions& o) {
  if (!std::isfinite(o.step) || o.step <= 0)
    throw Error("step must be a positive distance in metres (e.g. 0.01 for 10 mm), got " + number(o.step));
  if (!std::isfinite(o.standoff) || o.standoff <= 0)
    throw Error("standoff must be a positive distance in metres (e.g. 0.05 for 50 mm), got " + number(o.standoff));
  if (!std::isfinite(o.retreat_standoff) || o.retreat_standoff < 0)
    throw Error("retreat standoff must be 0 (the same as the standoff) or a positive distance in metres, got " +
                number(o.retreat_standoff));
  if (!std::isfinite(o.work_angle_deg) || std::abs(o.work_angle_deg) >= 90)
    throw Error("work angle must be between -90 and 90 deg, got " + number(o.work_angle_deg));
  if (!std::isfinite(o.travel_angle_deg) || std::abs(o.travel_angle_deg) >= 90)
    throw Error("travel angle must be between -90 and 90 deg, got " + number(o.travel_angle_deg));
}

const char* poseKindName(PoseKind kind) {
  switch (kind) {
    case PoseKind::approach: return "approach";
    case PoseKind::weld: return "weld";
    case PoseKind::retreat: return "retreat";
  }
  return "weld";
}

Eigen::Matrix3d torchFrame(const Eigen::Vector3d& travel, const Eigen::Vector3d& into_joint, double work_rad,
                           double travel_rad) {
  const double tn = travel.norm(), jn = into_joint.norm();
  if (!(tn > 0) || !(jn > 0)) throw Error("a torch frame needs a travel direction and a torch axis, got a zero vector");
  const Eigen::Vector3d x = travel / tn;
  Eigen::Vector3d z = into_joint / jn;
  z -= z.dot(x) * x;
  if (z.norm() < 1e-9) throw Error("the torch axis lies along the travel direction");
  z.normalize();
  Eigen::Matrix3d base;
  base.col(0) = x;
  base.col(1) = z.cross(x);
  base.col(2) = z;
  return base * Eigen::AngleAxisd(work_rad, Eigen::Vector3d::UnitX()).toRotationMatrix() *
         Eigen::AngleAxisd(travel_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

namespace {

struct CheckedLine {
  Eigen::Vector3d p0, p1, n0, n1;  // in the output frame; normals of unit length
};

// The row's endpoints and normals in the output frame, after the checks that
// make a torch frame from them meaningful.
CheckedLine checkLine(const LineRecord& l, const std::string& who, const SimilarityTransform* calibration) {
  if (!l.has_extra) throw Error(who + " has no plane normals (columns n0x n0y n0z n1x n1y n1z)");
  if (!finite(l.p0) || !finite(l.p1) || !finite(l.normal0) || !finite(l.normal1))
    throw Error(who + ": a coordinate or normal is not a number (NaN or infinite)");
  CheckedLine c{l.p0, l.p1, l.normal0, l.normal1};
  if (c.n0.norm() < 1e-6 || c.n1.norm() < 1e-6) throw Error(who + ": a plane normal is zero");
  if (calibration) {
    c.p0 = calibration->apply(c.p0);
    c.p1 = calibration->apply(c.p1);
    c.n0 = calibration->applyToDirection(c.n0);
    c.n1 = calibration->applyToDirection(c.n1);
  }
  const Eigen::Vector3d d = c.p1 - c.p0;
  if (d.norm() < kMinLength) throw Error(who + ": the line has zero length (p0 and p1 are the same point)");
  const Eigen::Vector3d x = d.normalized();
  c.n0.normalize();
  c.n1.normalize();
  for (const Eigen::Vector3d* n : {&c.n0, &c.n1}) {
    const double tilt = std::abs(90.0 - angleDeg(*n, x));
    if (tilt > kMaxNormalTiltDeg)
      throw Error(who + ": plane normal " + (n == &c.n0 ? "n0" : "n1") + " is " + number(tilt) +
                  " deg from perpendicular to the line, so it belongs to another line (was the line moved without "
                  "its normals?)");
  }
  if ((c.n0 + c.n1).norm() < 1e-3)
    throw Error(who + ": its two planes face opposite ways (normals 180 deg apart), there is no joint to aim into");
  return c;
}

SeamPoses lineSeam(const LineRecord& l, const std::string& who, const SeamSettings& settings,
                   const SimilarityTransform* calibration) {
  const PoseOptions& o = settings.pose;
  validatePoseOptions(o);
  CheckedLine c = checkLine(l, who, calibration);
  if (settings.reverse) std::swap(c.p0, c.p1);
  const Eigen::Vector3d d = c.p1 - c.p0, sum = c.n0 + c.n1;
  const double between = angleDeg(c.n0, c.n1);
  // The torch stays on the free side of both planes: its axis is between/2 from
  // each normal at zero work angle and may turn until it is 90 deg from one.
  const double limit = 90.0 - between / 2;
  if (std::abs(o.work_angle_deg) >= limit)
    throw Error(who + ": a work angle of " + number(o.work_angle_deg) + " deg tilts the torch past plane " +
                (o.work_angle_deg > 0 ? "0" : "1") + "; its planes' normals are " + number(between) +
                " deg apart, so the work angle must stay within +-" + number(limit) + " deg");
  if (o.work_angle_deg != 0 && between < 0.5)
    throw Error(who + ": its two planes are parallel, so a work angle has no plane to tilt toward");

  const Eigen::Matrix3d base = torchFrame(d, -sum, 0, 0);
  // Tilting toward plane 0 moves the torch body (-z) away from n0; a turn by
  // +a about x moves it toward +y, so the sign depends on which side n0 is.
  const double sign = base.col(1).dot(c.n0) > 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d frame = torchFrame(d, -sum, sign * o.work_angle_deg * kDeg, o.travel_angle_deg * kDeg);
  const Eigen::Quaterniond q = quaternionFromFrame(frame);

  SeamPoses seam;
  seam.id = l.id;
  seam.length = d.norm();
  seam.settings = settings;
  const int n = intervals(seam.length, o.step, who);
  for (int k = 0; k <= n; ++k) {
    Pose p;
    p.position = k == n ? c.p1 : Eigen::Vector3d(c.p0 + d * (static_cast<double>(k) / n));
    p.orientation = q;
    seam.poses.push_back(p);
  }
  addApproachAndRetreat(seam, o.standoff, o.retreat());
  return seam;
}

}  // namespace

PoseSet posesForLines(const LinesFile& file, const PoseOptions& o, const SimilarityTransform* calibration) {
  return posesForLines(file, std::vector<SeamSettings>(file.lines.size(), SeamSettings{o, false}), o, calibration);
}

PoseSet posesForLines(const LinesFile& file, const std::vector<SeamSettings>& per_line, const PoseOptions& defaults,
                      const SimilarityTransform* calibration) {
  validatePoseOptions(defaults);
  if (per_line.size() != file.lines.size())
    throw Error("weld settings for " + std::to_string(per_line.size()) + " seam(s) were given for " +
                std::to_string(file.lines.size()) + " line(s)");
  PoseSet set;
  set.options = defaults;
  set.frame = outputFrame(file.frame, calibration);
  if (file.lines.empty()) throw Error("there are no lines in the file, so there is no seam to make poses for");
  const bool anyNormals =
      std::any_of(file.lines.begin(), file.lines.end(), [](const LineRecord& l) { return l.has_extra; });
  if (!anyNormals)
    throw Error(
        "the lines file has only the endpoint columns, no plane normals (n0, n1); poses need the lines file "
        "that detect-edges writes (x0 y0 z0 x1 y1 z1 id n0x n0y n0z n1x n1y n1z concave length)");
  for (std::size_t i = 0; i < file.lines.size(); ++i) {
    const LineRecord& l = file.lines[i];
    const std::string who = "row " + std::to_string(i + 1) + (l.has_extra ? " (id " + std::to_string(l.id) + ")" : "");
    set.seams.push_back(lineSeam(l, who, per_line[i], calibration));
    if (!l.concave)
      set.warnings.push_back(who +
                             " is a convex edge (an outside corner, not a fillet); its torch aims at the edge "
                             "from outside. Remove the row if it is not a weld");
  }
  requireUniqueIds(set.seams);
  return set;
}

PoseSet posesForPaths(const std::vector<OrientedPath>& paths, const std::string& frame, const PoseOptions& o,
                      const SimilarityTransform* calibration) {
  validatePoseOptions(o);
  PoseSet set;
  set.options = o;
  set.frame = outputFrame(frame, calibration);
  if (paths.empty()) throw Error("there are no path rows in the file, so there is no seam to make poses for");
  const double work = o.work_angle_deg * kDeg, travelAngle = o.travel_angle_deg * kDeg;

  for (const OrientedPath& path : paths) {
    const std::string who = "path " + std::to_string(path.id);
    if (path.points.size() < 2)
      throw Error(who + " has " + std::to_string(path.points.size()) + " row(s); a seam needs at least 2");
    std::vector<OrientedPoint> pts = path.points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      OrientedPoint& p = pts[i];
      const std::string at = who + ", point " + std::to_string(i + 1);
      if (!finite(p.position) || !finite(p.tangent) || !finite(p.normal))
        throw Error(at + ": a coordinate, tangent or normal is not a number (NaN or infinite)");
      if (p.tangent.norm() < 1e-6 || p.normal.norm() < 1e-6) throw Error(at + ": the tangent or the normal is zero");
      if (calibration) {
        p.position = calibration->apply(p.position);
        p.tangent = calibration->applyToDirection(p.tangent);
        p.normal = calibration->applyToDirection(p.normal);
      }
      p.tangent.normalize();
      p.normal.normalize();
      const double tilt = std::abs(90.0 - angleDeg(p.normal, p.tangent));
      if (tilt > kMaxNormalTiltDeg)
        throw Error(at + ": the normal is " + number(tilt) + " deg from perpendicular to the tangent");
    }
    std::vector<double> s(pts.size(), 0.0);
    double agreement = 0;  // > 0 when the tangents point the way the rows go
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Eigen::Vector3d chord = pts[i].position - pts[i - 1].position;
      s[i] = s[i - 1] + chord.norm();
      agreement += (pts[i].tangent + pts[i - 1].tangent).dot(chord);
    }
    const double length = s.back();
    if (length < kMinLength) throw Error(who + " has zero length (all its rows are at one point)");
    if (agreement < 0)
      throw Error(who + ": the tangents point against the order of the rows; the rows must be in travel order");

    SeamPoses seam;
    seam.id = path.id;
    seam.length = length;
    const int n = intervals(length, o.step, who);
    std::size_t j = 0;
    for (int k = 0; k <= n; ++k) {
      const double sk = k == n ? length : length * k / n;
      while (j + 2 < pts.size() && s[j + 1] < sk) ++j;
      const double seg = s[j + 1] - s[j];
      const double u = seg > 0 ? std::clamp((sk - s[j]) / seg, 0.0, 1.0) : 0.0;
      const OrientedPoint& a = pts[j];
      const OrientedPoint& b = pts[j + 1];
      // Linear blends of unit vectors, renormalised: the rows are dense enough
      // that a slerp would differ by far less than the spline's own error. At a
      // cusp the blend can vanish; the nearer row's vector then stands.
      auto blend = [u](const Eigen::Vector3d& va, const Eigen::Vector3d& vb) {
        const Eigen::Vector3d v = (1 - u) * va + u * vb;
        return v.norm() > 1e-6 ? Eigen::Vector3d(v.normalized()) : (u < 0.5 ? va : vb);
      };
      Pose p;
      p.position = (1 - u) * a.position + u * b.position;
      const Eigen::Vector3d tangent = blend(a.tangent, b.tangent), normal = blend(a.normal, b.normal);
      p.orientation = quaternionFromFrame(torchFrame(tangent, -normal, work, travelAngle));
      seam.poses.push_back(p);
    }
    seam.settings.pose = o;
    addApproachAndRetreat(seam, o.standoff, o.retreat());
    set.seams.push_back(std::move(seam));
  }
  requireUniqueIds(set.seams);
  return set;
}

}  // namespace seamline::poses
