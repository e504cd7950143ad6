#pragma once
// Small, independent readers of the robot programs seamline_poses writes, so the
// tests can check numbers, units and the order of moves without trusting the
// writer's own code. They parse only what the writers produce.
#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace seamline::testing {

struct RapidTarget {
  Eigen::Vector3d trans_mm = Eigen::Vector3d::Zero();    // as written: millimetres
  Eigen::Vector4d quaternion = Eigen::Vector4d::Zero();  // q1..q4 as written
  std::string confdata, extax;                           // the raw bracketed text
};

struct RapidMove {
  std::string instruction;  // MoveJ or MoveL
  std::string target, speed, zone, tool, wobj;
  bool arc_on_after = false;   // a "! ARC ON" comment follows this move
  bool arc_off_after = false;  // a "! ARC OFF" comment follows this move
};

struct RapidModule {
  std::string name;
  std::map<std::string, RapidTarget> targets;
  std::map<std::string, std::string> constants;  // speeddata/zonedata name -> bracketed value
  std::vector<std::string> main_calls;           // the PROC names main calls, in order
  std::vector<std::string> main_other;           // main's other statements (ConfJ\Off ...)
  std::map<std::string, std::vector<RapidMove>> procs;
};

// Throws std::runtime_error on a line it does not understand.
RapidModule parseRapidModule(const std::string& text);

struct UrMove {
  std::string instruction;                                    // movej or movel
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         // as written: metres
  Eigen::Vector3d rotation_vector = Eigen::Vector3d::Zero();  // rad
  std::string a, v;                                           // the argument text
  double r = 0;                                               // blend radius, 0 when absent
  int seam = -1;                                              // from the "# seam K:" comment before it
  bool arc_on_after = false, arc_off_after = false;
};

struct UrProgram {
  std::string name;
  std::map<std::string, double> variables;  // name = number at the top
  std::vector<UrMove> moves;
  bool layout_ok = false;  // "def" and "end" in column 1, every other line indented (URControl's rule)
};

UrProgram parseUrScript(const std::string& text);

}  // namespace seamline::testing
