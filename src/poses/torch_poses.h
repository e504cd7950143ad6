#pragma once
// Torch poses along seams: where the tool centre point goes and how the torch is
// held, from a line seam's two plane normals or a path's surface normal, with a
// work and a travel angle, sampled every `step` metres, with an approach and a
// retreat pose. Conventions (docs/robot-programs.md):
//   tool z points from the torch into the joint, tool x along the travel
//   direction, tool y = z x x (right-handed).
//   Line seam (p0 -> p1, free-space normals n0, n1): z = -(n0 + n1) / |n0 + n1|
//   at zero angles, the bisector of the joint.
//   Path seam (tangent t, surface normal n): z = -n.
//   work angle: a rotation about the seam (tool x). A line's torch tilts toward
//   plane 0 for a positive angle (its axis closes on plane 0's surface by that
//   many degrees); a path's torch turns about +x by the right-hand rule (its
//   body swings toward tool +y).
//   travel angle: a rotation about tool y after the work angle; positive is push
//   (tool z leans toward the travel direction, the torch body trails).
// Internally metres and radians; the options take degrees because people type them.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "core/lines_file.h"
#include "core/oriented_path.h"
#include "core/types.h"

namespace seamline::poses {

struct PoseOptions {
  double work_angle_deg = 0.0;    // deg from the bisector (lines) or the normal (paths), within (-90, 90)
  double travel_angle_deg = 0.0;  // deg about tool y, + = push, within (-90, 90)
  double step = 0.010;            // m between weld poses at most; the two ends are always poses
  double standoff = 0.050;        // m from the first weld pose back along tool z (> 0): the approach
  double retreat_standoff = 0;    // m from the last weld pose back along tool z; 0: the same as standoff

  bool operator==(const PoseOptions& o) const {
    return work_angle_deg == o.work_angle_deg && travel_angle_deg == o.travel_angle_deg && step == o.step &&
           standoff == o.standoff && retreat_standoff == o.retreat_standoff;
  }
  bool operator!=(const PoseOptions& o) const { return !(*this == o); }
  double retreat() const { return retreat_standoff > 0 ? retreat_standoff : standoff; }  // m
};

// How one seam is welded: its torch options and its direction (reverse: from
// the line's p1 to its p0). A seam without settings of its own takes the defaults.
struct SeamSettings {
  PoseOptions pose;
  bool reverse = false;

  bool operator==(const SeamSettings& o) const { return pose == o.pose && reverse == o.reverse; }
  bool operator!=(const SeamSettings& o) const { return !(*this == o); }
};

// Throws Error for a step or standoff that is not a positive number, a retreat
// standoff that is negative, or an angle outside (-90, 90) deg.
void validatePoseOptions(const PoseOptions& options);

enum class PoseKind { approach, weld, retreat };
const char* poseKindName(PoseKind kind);  // "approach", "weld", "retreat"

struct Pose {
  PoseKind kind = PoseKind::weld;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // m, the tool centre point
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // tool frame in the output frame, w >= 0

  Eigen::Matrix3d frame() const { return orientation.toRotationMatrix(); }  // columns: tool x, y, z
};

struct SeamPoses {
  int id = 0;               // the line's id, the path's id (0 for a single path file)
  double length = 0;        // m along the seam, in the output frame
  std::vector<Pose> poses;  // approach, weld ..., retreat
  SeamSettings settings;    // what made them (the set's options unless the seam has its own)
};

struct PoseSet {
  std::string frame = "sensor";  // the frame of the poses: "sensor" or "robot"
  std::string source;            // the input file, for the headers of the outputs (may be empty)
  PoseOptions options;
  std::vector<SeamPoses> seams;
  std::vector<std::string> warnings;  // for the user: e.g. a convex edge among the seams
};

// One row of a path or paths file.

// The tool frame for a travel direction and the direction from the torch into
// the joint at zero angles. `travel` is kept exactly (it is the reference of the
// travel angle); `into_joint` is made orthogonal to it. Then the frame turns by
// `work_rad` about tool x and by `travel_rad` about the new tool y. Throws Error
// when the two directions are parallel.
Eigen::Matrix3d torchFrame(const Eigen::Vector3d& travel, const Eigen::Vector3d& into_joint, double work_rad,
                           double travel_rad);

// Every line of the file becomes a seam (its id, p0 -> p1). The file needs the
// normals columns that detect-edges writes. With a calibration, the seams are
// mapped first (points by apply, directions by the rotation) and then sampled,
// so step and standoff are metres of the robot frame; scale affects positions only.
// Throws Error naming the row: no normals, zero length, NaN, planes facing opposite
// ways, normals that do not belong to the line, a work angle past a plane, an
// input already in the robot frame together with a calibration.
PoseSet posesForLines(const LinesFile& lines, const PoseOptions& options,
                      const SimilarityTransform* calibration = nullptr);
// The same with settings per line (`per_line[i]` for `lines.lines[i]`, as many as
// lines); `defaults` are the set's options, which the outputs' headers describe
// (a seam whose settings differ is listed there with them). Throws Error as
// above, and for a count that does not match.
PoseSet posesForLines(const LinesFile& lines, const std::vector<SeamSettings>& per_line, const PoseOptions& defaults,
                      const SimilarityTransform* calibration = nullptr);

// Paths (extract-seam's path file, or the paths file of curved seams): the pose
// at a distance s along the polyline interpolates position, tangent and normal
// between the two rows around s. Throws Error for fewer than 2 rows, NaN, zero
// length, a normal along the tangent, tangents against the row order.
PoseSet posesForPaths(const std::vector<OrientedPath>& paths, const std::string& frame, const PoseOptions& options,
                      const SimilarityTransform* calibration = nullptr);

}  // namespace seamline::poses
