// The ABB RAPID module writer (docs/robot-programs.md#abb-rapid).
#include <string>

#include "poses/program_text.h"
#include "poses/robot_programs.h"

namespace seamline::poses {

namespace {

using detail::format;
using detail::tidy;

std::string targetName(int seam, const Pose& p, std::size_t weldIndex, int digits) {
  if (p.kind == PoseKind::approach) return format("s%d_a", seam);
  if (p.kind == PoseKind::retreat) return format("s%d_r", seam);
  return format("s%d_w%0*zu", seam, digits, weldIndex);
}

std::string robtarget(const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  // confdata [cf1,cf4,cf6,cfx] = 0 and extax 9E+09 (no external axis): the
  // documented placeholders, see the module header.
  return format("[[%.3f,%.3f,%.3f],[%.8f,%.8f,%.8f,%.8f],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]]",
                tidy(p.position.x() * 1000, 3), tidy(p.position.y() * 1000, 3), tidy(p.position.z() * 1000, 3),
                tidy(q.w(), 8), tidy(q.x(), 8), tidy(q.y(), 8), tidy(q.z(), 8));
}

std::string speeddata(double metresPerSecond) {
  // v_ori, v_leax, v_reax as in ABB's predefined v10 ... v1000.
  return format("[%g,500,5000,1000]", metresPerSecond * 1000);
}

}  // namespace

std::string formatRapidModule(const PoseSet& poses, const ProgramOptions& o) {
  validateProgramOptions(o);
  const std::string& tool = o.tool;
  const std::string wobj = "\\WObj:=" + o.wobj;
  const double blendMm = o.blend * 1000;
  const std::string zone = blendMm > 0 ? "zSeamline" : "fine";

  std::string s = "MODULE " + o.name + "\n";
  s += detail::describePoses(poses, "  !", "an ABB RAPID module", "the work object " + o.wobj + " must be this frame.");
  s += "  ! Targets in mm; orientation [q1,q2,q3,q4] = [w,x,y,z], the unit quaternion of the tool\n"
       "  ! frame in the work object.\n"
       "  !\n"
       "  ! This module moves the torch only. The integrator must still fill in:\n"
       "  ! - Arc on/off: the arc is NOT switched. '! ARC ON' and '! ARC OFF' mark where it starts\n"
       "  !   and ends: replace the MoveL onto the seam by ArcLStart, the weld MoveL by ArcL and the\n"
       "  !   last one by ArcLEnd (seamdata, welddata, and weavedata for weaving), or set the\n"
       "  !   welding signals there.\n"
       "  ! - TCP: the tool " +
       tool +
       " must exist, its TCP at the wire tip, its z along the torch.\n"
       "  ! - Configuration: every target has confdata [0,0,0,0], a placeholder. main switches\n"
       "  !   configuration monitoring off (ConfJ\\Off, ConfL\\Off) so that the robot takes the\n"
       "  !   configuration nearest its current one. Teach the first target of each seam, copy its\n"
       "  !   confdata here and switch monitoring back on (ConfJ\\On, ConfL\\On).\n"
       "  ! - External axes: extax [9E+09,...] means none (9E+09 marks an unused axis).\n"
       "  ! - Speeds and zone: the constants below.\n";
  s += "  CONST speeddata vSeamlineWeld := " + speeddata(o.weld_speed) + ";  ! along the seam\n";
  s += "  CONST speeddata vSeamlineApproach := " + speeddata(o.approach_speed) + ";  ! onto and off the seam\n";
  s += "  CONST speeddata vSeamlineAir := " + speeddata(o.air_speed) + ";  ! MoveJ to the approach targets\n";
  if (blendMm > 0)
    // Scaled like ABB's z1 = [FALSE,1,1,1,0.1,1,0.1]; the controller shrinks a
    // zone that would overlap the next one by itself.
    s += format("  CONST zonedata zSeamline := [FALSE,%g,%g,%g,%g,%g,%g];  ! between weld targets\n", blendMm, blendMm,
                blendMm, blendMm / 10, blendMm, blendMm / 10);

  for (const SeamPoses& seam : poses.seams) {
    const std::size_t welds = seam.poses.size() >= 2 ? seam.poses.size() - 2 : 0;
    const int digits = static_cast<int>(std::to_string(welds > 0 ? welds - 1 : 0).size());
    s += format("  ! seam %d: %.1f mm, %zu weld targets\n", seam.id, seam.length * 1000, welds);
    std::size_t w = 0;
    for (const Pose& p : seam.poses) {
      const std::size_t index = p.kind == PoseKind::weld ? w++ : 0;
      s += "  CONST robtarget " + targetName(seam.id, p, index, digits) + " := " + robtarget(p) + ";\n";
    }
  }

  s += "\n  PROC main()\n    ConfJ\\Off;\n    ConfL\\Off;\n";
  for (const SeamPoses& seam : poses.seams) s += format("    Seam%d;\n", seam.id);
  s += "  ENDPROC\n";

  for (const SeamPoses& seam : poses.seams) {
    const std::size_t welds = seam.poses.size() >= 2 ? seam.poses.size() - 2 : 0;
    const int digits = static_cast<int>(std::to_string(welds > 0 ? welds - 1 : 0).size());
    s += format("\n  PROC Seam%d()\n", seam.id);
    std::size_t w = 0;
    for (const Pose& p : seam.poses) {
      const std::size_t index = p.kind == PoseKind::weld ? w++ : 0;
      const std::string name = targetName(seam.id, p, index, digits);
      if (p.kind == PoseKind::approach) {
        s += "    MoveJ " + name + ", vSeamlineAir, fine, " + tool + wobj + ";\n";
      } else if (p.kind == PoseKind::retreat) {
        s += "    MoveL " + name + ", vSeamlineApproach, fine, " + tool + wobj + ";\n";
      } else if (index == 0) {
        s += "    MoveL " + name + ", vSeamlineApproach, fine, " + tool + wobj + ";\n";
        s += "    ! ARC ON: the arc starts here (ArcLStart instead of the MoveL above, or the welding signals)\n";
      } else {
        const bool last = index + 1 == welds;
        s += "    MoveL " + name + ", vSeamlineWeld, " + (last ? std::string("fine") : zone) + ", " + tool + wobj +
             ";\n";
        if (last)
          s += "    ! ARC OFF: the arc ends here (ArcLEnd instead of the MoveL above, or the welding signals)\n";
      }
    }
    s += "  ENDPROC\n";
  }
  s += "ENDMODULE\n";
  return s;
}

}  // namespace seamline::poses
