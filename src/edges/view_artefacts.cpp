#include "edges/view_artefacts.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/angles.h"
#include "edges/voxel_grid.h"

namespace seamline::edges {

namespace {

std::size_t viewOf(const VoxelGrid& grid, std::uint32_t v, const ViewSensors& sensors) {
  return std::min<std::size_t>(grid.view(v), sensors.size() - 1);
}

// Each capture's share of the plane's voxels (one entry without captures).
std::vector<std::size_t> voxelsPerView(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors) {
  std::vector<std::size_t> count(sensors.size(), 0);
  for (std::uint32_t v : p.voxels) ++count[viewOf(grid, v, sensors)];
  return count;
}

// Seen from its voxels, the plane points at the sensor of the capture that
// holds most of them (within 3 deg, or the threshold): a fan of that capture's
// flying pixels along its rays past a depth edge, or one scan line of a line
// scanner.
bool throughOwnSensor(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, double threshold) {
  if (p.voxels.empty()) return false;
  const Eigen::Vector3d centre = grid.meanCentroid(p.voxels);
  const std::vector<std::size_t> count = voxelsPerView(grid, p, sensors);
  const Eigen::Vector3d& s = sensors[std::max_element(count.begin(), count.end()) - count.begin()];
  const double d = std::abs(p.model.signedDistance(s));
  return d < threshold || d < std::sin(3 * kDeg) * (s - centre).norm();
}

// Why: a surface seen at 82 deg or more stretches the sensor's pattern more
// than sevenfold; structured light and active stereo lose it (the simulator
// returns nothing past 81 deg), so what lies there is made by the sensor: the
// correlation window averages the disparity across a depth edge into a ramp
// along the rays, as narrow in the image as the window. A real table seen that
// flat is wide in the image and stays.
bool edgeOnFrom(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, std::size_t view,
                const ViewArtefactParams& params) {
  const Eigen::Vector3d& s = sensors[view];
  std::vector<Eigen::Vector3d> own;
  for (std::uint32_t v : p.voxels)
    if (viewOf(grid, v, sensors) == view) own.push_back(grid.centroid(v));
  std::size_t edgeOn = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& c : own) {
    edgeOn += std::abs(p.model.normal.dot((c - s).normalized())) < std::cos(82 * kDeg);
    centre += c;
  }
  if (own.empty() || edgeOn * 2 <= own.size()) return false;
  centre /= double(own.size());
  // Seen edge-on, the plane's width in the image lies along its normal.
  const Eigen::Vector3d ray = (centre - s).normalized();
  const Eigen::Vector3d across = p.model.normal - p.model.normal.dot(ray) * ray;
  if (across.norm() < 1e-9) return false;
  std::vector<double> angle;
  angle.reserve(own.size());
  for (const auto& c : own)
    angle.push_back(std::asin(std::clamp((c - s).normalized().dot(across.normalized()), -1.0, 1.0)));
  std::sort(angle.begin(), angle.end());
  const double width = angle[angle.size() * 95 / 100] - angle[angle.size() * 5 / 100];
  // The widest correlation window (31 px) and a voxel on each side.
  return width < 32 * params.pitch + 2 * grid.voxelSize() / (centre - s).norm();
}

}  // namespace

double samplePitch(const VoxelGrid& grid, const ViewSensors& sensors, double spacing) {
  if (sensors.empty() || grid.size() == 0 || !(spacing > 0)) return 0;
  std::vector<double> range;
  const std::size_t stride = std::max<std::size_t>(1, grid.size() / 2000);
  for (std::uint32_t v = 0; v < grid.size(); v += static_cast<std::uint32_t>(stride))
    range.push_back((grid.centroid(v) - sensors[viewOf(grid, v, sensors)]).norm());
  std::nth_element(range.begin(), range.begin() + range.size() / 2, range.end());
  return range[range.size() / 2] > 0 ? spacing / range[range.size() / 2] : 0;
}

// Every capture that holds a quarter of the plane sees it edge-on: a face one
// capture sees squarely is a face.
bool isEdgeOnStrip(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors,
                   const ViewArtefactParams& params) {
  if (p.voxels.size() < 3 || sensors.empty()) return false;
  const std::vector<std::size_t> count = voxelsPerView(grid, p, sensors);
  bool any = false;
  for (std::size_t view = 0; view < count.size(); ++view) {
    if (count[view] * 4 < p.voxels.size()) continue;
    if (!edgeOnFrom(grid, p, sensors, view, params)) return false;
    any = true;
  }
  return any;
}

namespace {

// The plane's voxels as cells of its own 2-D grid along its long axis, one
// byte a cell of their box: bit 0 holds a voxel, bit 1 seen through.
struct PlaneCells {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), e1, e2;
  double cell = 0, lo1 = 0, lo2 = 0;
  std::int64_t n1 = 0, n2 = 0;
  std::size_t occupied = 0;
  std::vector<std::uint8_t> bits;

  // The cell of x's projection, -1 outside the box.
  std::int64_t at(const Eigen::Vector3d& x) const {
    const Eigen::Vector3d r = x - centre;
    const auto i = static_cast<std::int64_t>(std::floor((r.dot(e1) - lo1) / cell));
    const auto j = static_cast<std::int64_t>(std::floor((r.dot(e2) - lo2) / cell));
    return i < 0 || j < 0 || i >= n1 || j >= n2 ? -1 : i * n2 + j;
  }
  bool nearOccupied(std::int64_t k) const {
    const std::int64_t i = k / n2, j = k % n2;
    for (std::int64_t a = std::max<std::int64_t>(0, i - 1); a <= std::min(n1 - 1, i + 1); ++a)
      for (std::int64_t b = std::max<std::int64_t>(0, j - 1); b <= std::min(n2 - 1, j + 1); ++b)
        if (bits[a * n2 + b] & 1) return true;
    return false;
  }
};

// Boxes of more cells are not tested (a wall 20 m long at 5 mm).
constexpr double kMaxBoxCells = 16e6;

PlaneCells cellsOf(const VoxelGrid& grid, const Plane& p) {
  PlaneCells c;
  c.cell = grid.voxelSize();
  // The axes from at most about 2000 of its voxels: they need not be exact.
  const std::size_t stride = std::max<std::size_t>(1, p.voxels.size() / 2000);
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.voxels.size(); i += stride, ++n) c.centre += grid.centroid(p.voxels[i]);
  c.centre /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p.voxels.size(); i += stride) {
    const Eigen::Vector3d r = grid.centroid(p.voxels[i]) - c.centre;
    cov += r * r.transpose();
  }
  c.e1 = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(2);
  c.e1 = (c.e1 - c.e1.dot(p.model.normal) * p.model.normal).normalized();
  c.e2 = p.model.normal.cross(c.e1);
  double hi1 = -1e300, hi2 = -1e300;
  c.lo1 = c.lo2 = 1e300;
  for (std::uint32_t v : p.voxels) {
    const Eigen::Vector3d r = grid.centroid(v) - c.centre;
    c.lo1 = std::min(c.lo1, r.dot(c.e1)), hi1 = std::max(hi1, r.dot(c.e1));
    c.lo2 = std::min(c.lo2, r.dot(c.e2)), hi2 = std::max(hi2, r.dot(c.e2));
  }
  const double n1 = std::floor((hi1 - c.lo1) / c.cell) + 1, n2 = std::floor((hi2 - c.lo2) / c.cell) + 1;
  if (n1 * n2 > kMaxBoxCells) return c;
  c.n1 = static_cast<std::int64_t>(n1), c.n2 = static_cast<std::int64_t>(n2);
  c.bits.assign(static_cast<std::size_t>(c.n1 * c.n2), 0);
  for (std::uint32_t v : p.voxels)
    if (const std::int64_t k = c.at(grid.centroid(v)); k >= 0 && !(c.bits[k] & 1)) {
      c.bits[k] |= 1;
      ++c.occupied;
    }
  return c;
}

// The plane's voxels fall into two or more connected pieces, and most of its
// voxels lie in pieces whose own points are not flat along the plane (more
// than 20 deg off it): narrow strips it merely passes through.
bool piecesDisagree(const VoxelGrid& grid, const Plane& p) {
  std::vector<std::uint8_t> mark(grid.size(), 0);  // 1: the plane's, 2: visited
  for (std::uint32_t v : p.voxels) mark[v] = 1;
  std::size_t pieces = 0, off = 0, judged = 0;
  std::vector<std::uint32_t> queue;
  for (std::uint32_t seed : p.voxels) {
    if (mark[seed] != 1) continue;
    mark[seed] = 2;
    queue.assign(1, seed);
    Moments m;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      m.add(grid.moments(queue[q]));
      for (auto it = grid.neighboursBegin(queue[q]); it != grid.neighboursEnd(queue[q]); ++it)
        if (mark[*it] == 1) {
          mark[*it] = 2;
          queue.push_back(*it);
        }
    }
    ++pieces;
    // A piece too small to have a plane of its own is not judged.
    const PlaneFit own = fitPlane(m, grid.reference());
    if (queue.size() < 3 || !own.ok) continue;
    judged += queue.size();
    if (std::abs(own.plane.normal.dot(p.model.normal)) < std::cos(20 * kDeg)) off += queue.size();
  }
  return pieces >= 2 && off * 2 > judged;
}

}  // namespace

// Why: a sensor does not see through a surface. A plane whose extent its
// sensors look through, to points well behind it, over more cells than it has
// surface, made of pieces that are not flat along it, is not one surface:
// RANSAC laid it across strips too narrow for planes of their own (a web's top
// edge and a plate's front face) with free space between them. Coplanar faces
// apart (a channel's two flanges) are each flat along it and stay. Cells next
// to the plane's own are not counted: rays graze its edges.
bool isSeenThrough(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors,
                   const ViewArtefactParams& params) {
  if (p.voxels.size() < 3 || sensors.empty()) return false;
  PlaneCells c = cellsOf(grid, p);
  // A surface that fills half its box is not tested (a table with parts on it).
  if (c.bits.empty() || c.occupied * 2 >= c.bits.size() || !piecesDisagree(grid, p)) return false;
  const double behind = 3 * params.threshold;
  std::size_t through = 0;
  for (std::uint32_t w = 0; w < grid.size(); ++w) {
    const Eigen::Vector3d& s = sensors[viewOf(grid, w, sensors)];
    const double ds = p.model.signedDistance(s), dc = p.model.signedDistance(grid.centroid(w));
    if (std::abs(dc) < behind || std::abs(ds) < params.threshold || (ds > 0) == (dc > 0)) continue;
    const std::int64_t k = c.at(s + ds / (ds - dc) * (grid.centroid(w) - s));
    if (k >= 0 && !(c.bits[k] & 2) && !c.nearOccupied(k)) {
      c.bits[k] |= 2;
      if (++through > c.occupied) return true;
    }
  }
  return false;
}

void dropSeenThroughPlanes(std::vector<Plane>& planes, const VoxelGrid& grid, const ViewSensors& sensors,
                           const ViewArtefactParams& params) {
  if (sensors.empty() || (sensors.size() > 1 && !grid.splitByView())) return;
  planes.erase(std::remove_if(planes.begin(), planes.end(),
                              [&](const Plane& p) { return isSeenThrough(grid, p, sensors, params); }),
               planes.end());
}

void dropSensorArtefactPlanes(std::vector<Plane>& raw, const VoxelGrid& grid, const ViewSensors& sensors,
                              const ViewArtefactParams& params) {
  if (sensors.empty() || (sensors.size() > 1 && !grid.splitByView())) return;
  // One sensor: through it within the threshold; captures: also within 3 deg
  // of the own sensor's (their fans of flying pixels).
  auto artefact = [&](const Plane& p) {
    const bool through = sensors.size() == 1 ? std::abs(p.model.signedDistance(sensors.front())) < params.threshold
                                             : throughOwnSensor(grid, p, sensors, params.threshold);
    return through || isEdgeOnStrip(grid, p, sensors, params);
  };
  raw.erase(std::remove_if(raw.begin(), raw.end(), artefact), raw.end());
}

}  // namespace seamline::edges
