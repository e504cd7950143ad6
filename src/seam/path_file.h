#pragma once
// The path file v1 (docs/file-formats.md) and the --json report of extract-seam.
#include <string>

#include "core/types.h"
#include "seam/seam_pipeline.h"

namespace seamline::seam {

// "# seamline path v1", "# frame: ...", rows "x y z tx ty tz nx ny nz".
struct PathFile {
  std::string frame = "sensor";  // "sensor" or "robot"
  std::vector<OrientedPoint> points;
};

std::string formatPathFile(const std::vector<OrientedPoint>& path, const SimilarityTransform* robot);
void writePathFile(const std::vector<OrientedPoint>& path, const SimilarityTransform* robot, const std::string& file);
std::vector<OrientedPoint> readPathFile(const std::string& file);
// Throws Error naming the file and line of a row that is not 9 numbers.
PathFile parsePathFile(const std::string& text, const std::string& name);

std::string seamReportJson(const SeamResult& result, const SimilarityTransform* robot,
                           const std::vector<std::pair<std::string, double>>& extra_timings);

}  // namespace seamline::seam
