#include "core/oriented_path.h"

namespace seamline {

double pathLength(const std::vector<OrientedPoint>& points) {
  double l = 0;
  for (std::size_t i = 1; i < points.size(); ++i) l += (points[i].position - points[i - 1].position).norm();
  return l;
}

}  // namespace seamline
