// The Universal Robots URScript writer (docs/robot-programs.md#universal-robots-urscript).
#include <algorithm>
#include <string>

#include "poses/program_text.h"
#include "poses/robot_programs.h"
#include "poses/rotations.h"

namespace seamline::poses {

namespace {

using detail::format;
using detail::tidy;

std::string urPose(const Pose& p) {
  const Eigen::Vector3d r = rotationVector(p.orientation);
  return format("p[%.6f, %.6f, %.6f, %.6f, %.6f, %.6f]", tidy(p.position.x(), 6), tidy(p.position.y(), 6),
                tidy(p.position.z(), 6), tidy(r.x(), 6), tidy(r.y(), 6), tidy(r.z(), 6));
}

}  // namespace

std::string formatUrScript(const PoseSet& poses, const ProgramOptions& o) {
  validateProgramOptions(o);
  // URControl takes a script only when it begins with "def" in the first column,
  // every other line is indented and the last is "end": the header goes inside.
  std::string s = "def " + o.name + "():\n";
  s += detail::describePoses(poses, "  #", "a Universal Robots URScript program",
                             "it must be the robot's base frame (else pose_trans with a feature).");
  s += "  # Poses p[x, y, z, rx, ry, rz]: metres and the rotation vector (axis times angle, rad) of\n"
       "  # the tool frame in the base frame.\n"
       "  #\n"
       "  # This program moves the torch only. The integrator must still fill in:\n"
       "  # - Arc on/off: the arc is NOT switched. '# ARC ON' and '# ARC OFF' mark where it starts and\n"
       "  #   ends: set the welding outputs there (set_standard_digital_out) or call the welding\n"
       "  #   URCap's functions; weaving likewise.\n"
       "  # - TCP: set the torch's TCP (wire tip, z along the torch) with set_tcp or in the installation.\n"
       "  # - Configuration: movej to a pose lets the controller choose the joint solution nearest the\n"
       "  #   current joints; jog the arm near the first approach pose before running.\n"
       "  # - Speeds and accelerations: the variables below. Blend radii between weld poses are held\n"
       "  #   below 40% of the neighbouring steps (overlapping blends stop the robot).\n";
  s += format("  weld_v = %g  # m/s along the seam\n", o.weld_speed);
  s += format("  approach_v = %g  # m/s onto and off the seam\n", o.approach_speed);
  s += format("  linear_a = %g  # m/s^2 of the linear moves\n", o.linear_acceleration);
  s += format("  joint_v = %g  # rad/s of the joint moves to the approach poses\n", o.joint_speed);
  s += format("  joint_a = %g  # rad/s^2\n", o.joint_acceleration);

  for (const SeamPoses& seam : poses.seams) {
    const std::size_t welds = seam.poses.size() >= 2 ? seam.poses.size() - 2 : 0;
    s += format("  # seam %d: %.4f m, %zu weld poses\n", seam.id, seam.length, welds);
    std::size_t w = 0;
    for (std::size_t i = 0; i < seam.poses.size(); ++i) {
      const Pose& p = seam.poses[i];
      if (p.kind == PoseKind::approach) {
        s += "  movej(" + urPose(p) + ", a=joint_a, v=joint_v)\n";
      } else if (p.kind == PoseKind::retreat) {
        s += "  movel(" + urPose(p) + ", a=linear_a, v=approach_v)\n";
      } else if (w++ == 0) {
        s += "  movel(" + urPose(p) + ", a=linear_a, v=approach_v)\n  # ARC ON: the arc starts here\n";
      } else if (w == welds) {
        s += "  movel(" + urPose(p) + ", a=linear_a, v=weld_v)\n  # ARC OFF: the arc ends here\n";
      } else {
        const double before = (p.position - seam.poses[i - 1].position).norm();
        const double after = (seam.poses[i + 1].position - p.position).norm();
        const double r = std::min(o.blend, 0.4 * std::min(before, after));
        s +=
            "  movel(" + urPose(p) + ", a=linear_a, v=weld_v" + (r > 0 ? format(", r=%.6f", r) : std::string()) + ")\n";
      }
    }
  }
  s += "end\n";
  return s;
}

}  // namespace seamline::poses
