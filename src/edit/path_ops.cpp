#include "edit/path_ops.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace seamline::edit {

namespace {

// The samples after the first `length` metres of the path, the first of them
// interpolated where that length ends.
std::vector<OrientedPoint> dropFront(const std::vector<OrientedPoint>& p, double length) {
  double walked = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double step = (p[i].position - p[i - 1].position).norm();
    if (walked + step >= length) {
      const double f = step > 0 ? (length - walked) / step : 0;
      OrientedPoint cut;
      cut.position = p[i - 1].position + f * (p[i].position - p[i - 1].position);
      cut.tangent = ((1 - f) * p[i - 1].tangent + f * p[i].tangent).normalized();
      Eigen::Vector3d n = (1 - f) * p[i - 1].normal + f * p[i].normal;
      n -= n.dot(cut.tangent) * cut.tangent;
      cut.normal = n.norm() > 1e-12 ? Eigen::Vector3d(n.normalized()) : p[i].normal;
      std::vector<OrientedPoint> out{cut};
      // A sample closer than a micrometre to the cut would be a zero-length step.
      const std::size_t from = (p[i].position - cut.position).norm() < 1e-6 ? i + 1 : i;
      out.insert(out.end(), p.begin() + static_cast<std::ptrdiff_t>(std::min(from, p.size())), p.end());
      return out;
    }
    walked += step;
  }
  return {};
}

}  // namespace

OrientedPath trimPath(const OrientedPath& path, PathEnd end, double length) {
  if (!(length > 0) || !std::isfinite(length)) throw Error("trim a path by a length greater than 0");
  const double total = pathLength(path.points);
  if (total - length < 0.001)
    throw Error("trimming " + std::to_string(static_cast<int>(std::lround(length * 1000))) +
                " mm would leave less than 1 mm of the " + std::to_string(static_cast<int>(std::lround(total * 1000))) +
                " mm path");
  OrientedPath out = path;
  if (end == PathEnd::Start) {
    out.points = dropFront(path.points, length);
  } else {
    // The end, trimmed as the start of the reversed path, then turned back.
    out.points = reversePath(OrientedPath{path.id, dropFront(reversePath(path).points, length), path.name}).points;
  }
  return out;
}

OrientedPath reversePath(const OrientedPath& path) {
  OrientedPath out = path;
  std::reverse(out.points.begin(), out.points.end());
  for (auto& p : out.points) p.tangent = -p.tangent;
  return out;
}

}  // namespace seamline::edit
