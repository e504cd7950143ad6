#pragma once
// The paths file v1 (docs/file-formats.md): several curved seams in one file,
// "# seamline paths v1", "# frame: ...", rows "id x y z tx ty tz nx ny nz"; the
// rows of one seam are consecutive and in travel order.
#include <string>
#include <vector>

#include "core/oriented_path.h"

namespace seamline::seam {

struct PathsFile {
  std::string frame = "sensor";     // "sensor" or "robot"
  std::vector<OrientedPath> seams;  // in file order
};

std::string formatPathsFile(const PathsFile& file);
void writePathsFile(const PathsFile& file, const std::string& path);
// Throws Error naming the file and line: not 10 numbers, an id that is not a
// whole number, or the rows of one id split by another seam's rows.
PathsFile parsePathsFile(const std::string& text, const std::string& name);
PathsFile readPathsFile(const std::string& path);

}  // namespace seamline::seam
