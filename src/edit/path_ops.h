#pragma once
// The operator's tools on a colour-seam path (a polyline of samples with a
// tangent and a surface normal each): trim either end by a length, reverse the
// direction of travel. Plain functions over values; the workbench keeps the
// before and after as one undo step.
#include <string>
#include <vector>

#include "core/oriented_path.h"

namespace seamline::edit {

enum class PathEnd { Start, End };
// The path without its first (or last) `length` metres: samples inside are
// dropped and the new end is interpolated on the polyline. Throws Error when
// less than 1 mm would be left.
OrientedPath trimPath(const OrientedPath& path, PathEnd end, double length);
// Travelled the other way: the samples in reverse order, the tangents negated.
OrientedPath reversePath(const OrientedPath& path);

}  // namespace seamline::edit
