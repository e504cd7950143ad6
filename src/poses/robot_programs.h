#pragma once
// Robot programs from torch poses: an ABB RAPID module, a Universal Robots
// URScript program and a generic CSV (docs/robot-programs.md). They move the torch
// only: arc start and end, weaving, the TCP and the arm configuration are for the
// integrator, and each file says so in its header and marks the arc points.
#include <optional>
#include <string>

#include "poses/torch_poses.h"

namespace seamline::poses {

struct ProgramOptions {
  std::string name = "SeamlineWeld";  // RAPID module and URScript program name (an identifier)
  std::string tool = "tWeldGun";      // RAPID tooldata: must exist on the controller, TCP at the wire tip
  std::string wobj = "wobj0";         // RAPID wobjdata of the poses' frame (wobj0 = the robot base)
  double weld_speed = 0.010;          // m/s along the seam (RAPID writes mm/s)
  double approach_speed = 0.050;      // m/s of the linear moves onto and off the seam
  double air_speed = 0.250;           // m/s TCP speed of RAPID's MoveJ to an approach pose
  double linear_acceleration = 0.5;   // m/s^2, URScript movel a=
  double joint_speed = 1.0;           // rad/s, URScript movej v= (a joint speed: movej is a joint move)
  double joint_acceleration = 1.4;    // rad/s^2, URScript movej a=
  double blend = 0.001;  // m, corner blending between weld poses (RAPID zone, URScript r=); 0 stops at each

  bool operator==(const ProgramOptions& o) const {
    return name == o.name && tool == o.tool && wobj == o.wobj && weld_speed == o.weld_speed &&
           approach_speed == o.approach_speed && air_speed == o.air_speed &&
           linear_acceleration == o.linear_acceleration && joint_speed == o.joint_speed &&
           joint_acceleration == o.joint_acceleration && blend == o.blend;
  }
  bool operator!=(const ProgramOptions& o) const { return !(*this == o); }
};

// Throws Error for a name that is not an identifier of both languages, or a
// speed, acceleration or blend that is not a positive number (blend may be 0).
void validateProgramOptions(const ProgramOptions& options);

enum class ProgramFormat { poses, rapid, urscript, csv };
// "poses", "rapid", "urscript", "csv"; nullopt for anything else.
std::optional<ProgramFormat> programFormatFromName(const std::string& name);

// MODULE with one CONST robtarget per pose (mm, [q1,q2,q3,q4] = [w,x,y,z],
// confdata [0,0,0,0], extax 9E+09), one PROC per seam (MoveJ approach, MoveL
// onto the seam, MoveL along it, MoveL retreat) and a PROC main calling them.
std::string formatRapidModule(const PoseSet& poses, const ProgramOptions& options);
// One def: movej to each approach pose, movel along the seam; p[x, y, z, rx, ry, rz]
// in metres with a rotation vector.
std::string formatUrScript(const PoseSet& poses, const ProgramOptions& options);
// Header row "seam,index,kind,frame,x,y,z,qw,qx,qy,qz,rx,ry,rz,a_deg,b_deg,c_deg":
// metres, quaternion, rotation vector (rad), Z-Y-X Euler angles (deg).
std::string formatPosesCsv(const PoseSet& poses);

// The chosen format's text (the poses file for ProgramFormat::poses).
std::string formatProgram(const PoseSet& poses, ProgramFormat format, const ProgramOptions& options);
// Written atomically: a failure leaves an existing file as it was.
void writeProgram(const PoseSet& poses, ProgramFormat format, const ProgramOptions& options, const std::string& path);
void writeRapidModule(const PoseSet& poses, const ProgramOptions& options, const std::string& path);
void writeUrScript(const PoseSet& poses, const ProgramOptions& options, const std::string& path);
void writePosesCsv(const PoseSet& poses, const std::string& path);

}  // namespace seamline::poses
