#pragma once
// The operator's tools on a colour-seam path (a polyline of samples with a
// tangent and a surface normal each): trim either end by a length, reverse the
// direction of travel. Plain functions over values; the workbench keeps the
// before and after as one undo step.
#include <string>
#include <vector>

#include "seam/seam_pipeline.h"

namespace seamline::edit {

struct SeamPath {
  int id = 0;
  std::vector<seam::PathPoint> points;  // in travel order
  std::string name;
  bool operator==(const SeamPath& o) const;
};

double pathLength(const std::vector<seam::PathPoint>& points);

enum class PathEnd { Start, End };
// The path without its first (or last) `length` metres: samples inside are
// dropped and the new end is interpolated on the polyline. Throws Error when
// less than 1 mm would be left.
SeamPath trimPath(const SeamPath& path, PathEnd end, double length);
// Travelled the other way: the samples in reverse order, the tangents negated.
SeamPath reversePath(const SeamPath& path);

}  // namespace seamline::edit
