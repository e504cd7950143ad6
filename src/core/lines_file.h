#pragma once
// The lines file v1 that the path planner reads (see docs/file-formats.md).
#include <Eigen/Core>

#include <string>
#include <vector>

namespace seamline {

struct LineRecord {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  // Optional columns; a file with only the six endpoint columns leaves has_extra false.
  bool has_extra = false;
  int id = 0;
  Eigen::Vector3d normal0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal1 = Eigen::Vector3d::Zero();
  bool concave = false;
  // The operator's name for the line (empty: none), written as a "# name: ..."
  // comment line just before the row, so readers of the numbers skip it.
  std::string name;
  // What the engine says of the line (its joint and fit-up), written as a
  // comment row before the name's and the line's; not read back.
  std::string comment;

  double length() const { return (p1 - p0).norm(); }
};

struct LinesFile {
  std::string frame = "sensor";  // "sensor" or "robot"
  std::vector<LineRecord> lines;
};

void writeLinesFile(const LinesFile& file, const std::string& path);
std::string formatLinesFile(const LinesFile& file);
LinesFile readLinesFile(const std::string& path);
LinesFile parseLinesFile(const std::string& text, const std::string& name);

}  // namespace seamline
