#include "poses/program_files.h"

#include <algorithm>
#include <cctype>

#include "poses/program_text.h"

namespace seamline::poses {

std::optional<ProgramFormat> programFormatFromExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::nullopt;
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".mod") return ProgramFormat::rapid;
  if (ext == ".script") return ProgramFormat::urscript;
  if (ext == ".csv") return ProgramFormat::csv;
  if (ext == ".txt") return ProgramFormat::poses;
  return std::nullopt;
}

const char* programFormatName(ProgramFormat format) {
  switch (format) {
    case ProgramFormat::poses: return "poses";
    case ProgramFormat::rapid: return "rapid";
    case ProgramFormat::urscript: return "urscript";
    case ProgramFormat::csv: return "csv";
  }
  return "poses";
}

std::string poseCountSummary(const PoseSet& set) {
  std::size_t welds = 0;
  for (const SeamPoses& s : set.seams) welds += s.poses.size() - 2;
  return detail::format("%zu seam(s), %zu poses (%zu weld)", set.seams.size(), detail::poseCount(set), welds);
}

std::string frameWarning(const PoseSet& set, ProgramFormat format) {
  if (set.frame == "robot" || (format != ProgramFormat::rapid && format != ProgramFormat::urscript)) return "";
  return "the program is in the " + set.frame + " frame, not the robot's";
}

LinesFile asWrittenToLinesFile(const LinesFile& lines) { return parseLinesFile(formatLinesFile(lines), "the lines"); }

}  // namespace seamline::poses
