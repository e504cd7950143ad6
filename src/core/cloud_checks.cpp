#include "core/cloud_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/errors.h"
#include "core/grid_key.h"

namespace seamline {

namespace {
std::string fmt(double v, const char* f = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}  // namespace

CloudExtent measureExtent(const PointCloud& cloud) {
  CloudExtent e;
  std::vector<Eigen::Vector3f> finite;
  for (const auto& p : cloud.points) e.finite += isFinite(p);
  if (e.finite == 0) return e;
  // Percentiles of a strided sample of at most 200 k points: exact enough, O(n).
  const std::size_t stride = std::max<std::size_t>(1, e.finite / 200000);
  std::size_t k = 0;
  for (const auto& p : cloud.points) {
    if (!isFinite(p)) continue;
    if (k++ % stride == 0) finite.push_back(p);
  }
  std::vector<float> axis(finite.size());
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < finite.size(); ++i) axis[i] = finite[i][a];
    const std::size_t lo = finite.size() / 100, hi = finite.size() - 1 - finite.size() / 100;
    std::nth_element(axis.begin(), axis.begin() + lo, axis.end());
    e.lo[a] = axis[lo];
    std::nth_element(axis.begin(), axis.begin() + hi, axis.end());
    e.hi[a] = axis[hi];
  }
  Eigen::Vector3d side = e.hi - e.lo;
  std::sort(side.data(), side.data() + 3);
  e.spacing = std::sqrt(side[2] * std::max(side[1], 1e-3 * side[2]) / double(e.finite));
  return e;
}

void checkCloudIsInMetres(const PointCloud& cloud, const std::string& name) {
  const CloudExtent e = measureExtent(cloud);
  if (e.finite < 10) return;  // too few to tell; the pipeline says what is wrong
  const Eigen::Vector3d side = e.hi - e.lo;
  // In metres a scanned part or cell spans well under 20 m with points a few
  // millimetres apart; in millimetres both numbers are a thousand times larger.
  // No depth scan in metres has 20 cm between neighbouring points.
  if (side.maxCoeff() > 20 && e.spacing > 0.2)
    throw Error(
        "'" + name + "' looks like it is in millimetres, not metres: it spans " + fmt(side.x(), "%.0f") + " x " +
        fmt(side.y(), "%.0f") + " x " + fmt(side.z(), "%.0f") + " units with about " + fmt(e.spacing) +
        " between neighbouring points. Seamline works in metres: scale it by 0.001 (or another factor to metres)");
}

std::vector<std::string> overlapWarnings(const std::vector<PointCloud>& clouds, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  if (clouds.size() < 2) return out;
  double cell = 0.02;
  for (const auto& c : clouds) cell = std::max(cell, 4 * measureExtent(c).spacing);
  // Occupied cells per cloud, keyed like the grids (relative to one origin).
  const Eigen::Vector3d origin = [&] {
    for (const auto& c : clouds)
      for (const auto& p : c.points)
        if (isFinite(p)) return Eigen::Vector3d(p.cast<double>());
    return Eigen::Vector3d(Eigen::Vector3d::Zero());
  }();
  std::vector<std::vector<std::uint64_t>> cells(clouds.size());
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    for (const auto& p : clouds[k].points)
      if (isFinite(p)) cells[k].push_back(cellKey(p.cast<double>() - origin, cell));
    std::sort(cells[k].begin(), cells[k].end());
    cells[k].erase(std::unique(cells[k].begin(), cells[k].end()), cells[k].end());
  }
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    if (cells[k].empty()) continue;
    // Cells of the other clouds, with their 26 neighbours (registration error).
    std::vector<std::uint64_t> others;
    for (std::size_t j = 0; j < clouds.size(); ++j) {
      if (j == k) continue;
      for (std::uint64_t key : cells[j]) {
        const std::uint64_t ix = cellKeyField(key, 0), iy = cellKeyField(key, 1), iz = cellKeyField(key, 2);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) others.push_back(packCellKey(ix + dx, iy + dy, iz + dz));
      }
    }
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    std::size_t shared = 0;
    for (std::uint64_t key : cells[k]) shared += std::binary_search(others.begin(), others.end(), key);
    const double share = double(shared) / double(cells[k].size());
    if (share < 0.10)
      out.push_back("'" + (k < names.size() ? names[k] : "cloud " + std::to_string(k + 1)) +
                    "' overlaps the other clouds in only " + fmt(100 * share, "%.0f") + " % of its " +
                    fmt(cell * 1000, "%.0f") +
                    " mm cells: are the clouds registered into one frame? Unrelated surfaces give false seams");
  }
  return out;
}

void scaleCloud(PointCloud& cloud, double factor) {
  const float f = static_cast<float>(factor);
  for (auto& p : cloud.points) p *= f;
  cloud.sensor_origin *= f;
  for (auto& v : cloud.views) v.origin *= f;
}

void checkCellRange(const PointCloud& cloud, const std::vector<std::uint32_t>* indices, const Eigen::Vector3d& origin,
                    double cell, const std::string& key) {
  // The farthest point along each axis is a corner of the bounding box: one
  // pass of min and max, no division per point (this runs on every detection).
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  bool any = false;
  auto visit = [&](const Eigen::Vector3f& p) {
    if (!isFinite(p)) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    any = true;
  };
  if (indices) {
    for (auto i : *indices) visit(cloud.points[i]);
  } else {
    for (const auto& p : cloud.points) visit(p);
  }
  if (any) checkCellRange(lo, hi, origin, cell, key);
}

void checkCellRange(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Eigen::Vector3d& origin, double cell,
                    const std::string& key) {
  // One cell of margin for the neighbour lookups at +-1.
  const double limit = double(1 << 20) - 2;
  const double worst =
      std::max((lo.cast<double>() - origin).cwiseAbs().maxCoeff(), (hi.cast<double>() - origin).cwiseAbs().maxCoeff()) /
      cell;
  if (worst > limit)
    throw Error("the cloud reaches " + fmt(worst * cell, "%.4g") + " from " +
                (origin.isZero() ? std::string("the origin") : std::string("its first point")) + ", more than the " +
                fmt(limit * cell, "%.4g") + " that cells of " + key + " = " + fmt(cell) +
                " can hold (2^20 per direction); is it in millimetres (then scale it by 0.001)? Otherwise cut it down "
                "with the passthrough limits, or use larger cells");
}

}  // namespace seamline
