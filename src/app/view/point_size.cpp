#include "app/view/point_size.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace seamline::app {

namespace {

// Points of the sample in each occupied cell of side `cell`, m.
std::vector<int> cellCounts(const PointCloud& cloud, const std::vector<std::uint32_t>& sample, double cell) {
  std::unordered_map<std::uint64_t, int> cells;
  cells.reserve(sample.size());
  for (std::uint32_t i : sample) {
    const Eigen::Vector3f& p = cloud.points[i];
    // 21 bits a coordinate: cells of 1 cm reach 10 km, far beyond any cell.
    auto key = [&](float v) { return static_cast<std::uint64_t>(std::floor(v / cell) + (1 << 20)) & 0x1FFFFF; };
    ++cells[(key(p.x()) << 42) | (key(p.y()) << 21) | key(p.z())];
  }
  std::vector<int> counts;
  counts.reserve(cells.size());
  for (const auto& c : cells) counts.push_back(c.second);
  return counts;
}

}  // namespace

double arealSpacing(const PointCloud& cloud, const std::vector<std::uint32_t>& drawn) {
  if (drawn.size() < 10) return 0;
  // An even sample (the drawn order is shuffled already, so its start is one).
  const std::size_t n = std::min<std::size_t>(drawn.size(), 100000);
  const std::vector<std::uint32_t> sample(drawn.begin(), drawn.begin() + static_cast<std::ptrdiff_t>(n));
  const double thinned = double(drawn.size()) / double(n);
  for (double cell = 0.005; cell <= 1.0; cell *= 2) {
    std::vector<int> counts = cellCounts(cloud, sample, cell);
    std::nth_element(counts.begin(), counts.begin() + counts.size() / 2, counts.end());
    const double median = counts[counts.size() / 2] * thinned;
    // Enough points a cell that the cell's area per point means something.
    // A surface crosses a cell over 2/3 of its face on average (a plane's mean
    // section of a cube: its volume over its mean width, c^3 / 1.5 c).
    if (median >= 8 || cell * 2 > 1.0) return cell * std::sqrt(2.0 / 3.0 / median);
  }
  return 0;
}

double pointSizeFor(double spacing_m, double metres_per_pixel, const PointSizeRule& rule) {
  if (!(spacing_m > 0) || !(metres_per_pixel > 0)) return rule.min_px;
  return std::clamp(std::round(rule.cover * spacing_m / metres_per_pixel), rule.min_px, rule.max_px);
}

double metresPerPixel(vtkRenderer* renderer) {
  const int* size = renderer->GetSize();
  if (size[1] <= 0) return 0;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double span = camera->GetParallelProjection()
                          ? 2 * camera->GetParallelScale()
                          : 2 * camera->GetDistance() * std::tan(camera->GetViewAngle() * M_PI / 360.0);
  return span / size[1];
}

}  // namespace seamline::app
