#pragma once
// The lines file and the --json report of detect-edges.
#include <string>

#include "core/lines_file.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

// "seam 3: fillet, gap 0.0 mm, high-low 0.0 mm, weld metal 6.5 mm, 3 tacks,
// confidence 0.92": the lines file's comment row before each line (lengths
// times `scale`, the calibration's).
std::string describeFitUp(const EdgeLine& line, double scale);

// Lines in the sensor frame, or in the robot frame when `robot` is given.
LinesFile toLinesFile(const EdgeResult& result, const SimilarityTransform* robot);

// The curved seams as paths (point, tangent, normal), in the robot frame when
// `robot` is given: what --curves writes as a paths file.
struct CurvePath {
  int id = 0;
  std::vector<OrientedPoint> points;
};
std::vector<CurvePath> curvePaths(const EdgeResult& result, const SimilarityTransform* robot);

// The inlier-weighted median of the planes' rms, m: the noise as the planes see it.
double medianPlaneRms(const EdgeResult& result);
// One line for the log: sampling, noise and the parameters derived from them.
std::string describeScale(const EdgeResult& result);

// The edge report of docs/file-formats.md: planes, lines, corners, frame, timings_ms.
// `extra_timings` (e.g. load) come first; `total` covers the pipeline only.
std::string edgeReportJson(const EdgeResult& result, const PointCloud& cloud, const SimilarityTransform* robot,
                           const std::vector<std::pair<std::string, double>>& extra_timings);

}  // namespace seamline::edges
