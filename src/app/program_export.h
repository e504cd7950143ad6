#pragma once
// File > Export robot program and `seamline --export-program`: the kept seams,
// the lines in the lines table's order and then the kept paths (curved seams,
// colour paths), with the session's weld settings, through the engine's torch
// poses and writers (src/poses), written atomically. The same numbers as
// `seamline-cli poses` on the lines file (or, for paths alone, the paths file)
// of the same seams.
#include <QString>

#include <string>
#include <vector>

#include "poses/robot_programs.h"

namespace seamline::app {

class Session;

struct ProgramRequest {
  QString path;
  poses::ProgramFormat format = poses::ProgramFormat::rapid;
  bool robot_frame = false;  // needs the session's calibration
  std::vector<int> order;    // line uids in the table's order; lines not in it follow in the session's order
};

// What a written program was: for the status line, the log and stdout.
struct ProgramWritten {
  std::string summary;                // "2 seam(s), 34 poses (30 weld)"
  std::string frame;                  // "sensor" or "robot"
  std::vector<std::string> warnings;  // convex edges, a program outside the robot frame
};

// Where the seams came from, for the program's header: the session file, or
// the clouds when it is not saved.
std::string programSource(const Session& session);

// The poses of the request's seams. Throws Error with a plain message: no kept
// seam, the robot frame without a calibration, a line drawn by hand (it has no
// planes to aim between), a seam the engine refuses (the line named).
poses::PoseSet programPoses(const Session& session, const ProgramRequest& request);

// programPoses, then the file in the request's format (atomically: an existing
// file stays as it was when anything fails). Throws Error.
ProgramWritten writeProgramFile(const Session& session, const ProgramRequest& request);

}  // namespace seamline::app
