#pragma once
// What seamline-cli poses and the workbench share around the writers: the format
// of an output file's extension, the summary of a run, the frame warning, and the
// lines as a lines file holds them.
#include <optional>
#include <string>

#include "core/lines_file.h"
#include "poses/robot_programs.h"

namespace seamline::poses {

// ".mod" RAPID, ".script" URScript, ".csv" CSV, ".txt" the poses file (any
// letter case); nullopt for another extension or none.
std::optional<ProgramFormat> programFormatFromExtension(const std::string& path);
const char* programFormatName(ProgramFormat format);  // "poses", "rapid", "urscript", "csv"

// "2 seam(s), 34 poses (30 weld)".
std::string poseCountSummary(const PoseSet& poses);

// For a RAPID or URScript program whose poses are not in the robot frame: "the
// program is in the sensor frame, not the robot's" (the caller says how to get
// the robot's); empty otherwise. A poses file or CSV says its frame itself.
std::string frameWarning(const PoseSet& poses, ProgramFormat format);

// The lines rounded as the lines file writes them (six decimals, micrometres):
// poses made from these equal, digit for digit, the ones seamline-cli poses
// makes from the exported lines file.
LinesFile asWrittenToLinesFile(const LinesFile& lines);

}  // namespace seamline::poses
