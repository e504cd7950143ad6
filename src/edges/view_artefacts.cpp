#include "edges/view_artefacts.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "edges/voxel_grid.h"

namespace seamline::edges {

namespace {

std::size_t viewOf(const VoxelGrid& grid, std::uint32_t v, const ViewSensors& sensors) {
  return std::min<std::size_t>(grid.view(v), sensors.size() - 1);
}

// Seen from its voxels, the plane points at the sensor of the capture that
// holds most of them (within 3 deg, or the threshold): a fan of that capture's
// flying pixels along its rays past a depth edge, or one scan line of a line
// scanner.
bool throughOwnSensor(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, double threshold) {
  if (p.voxels.empty()) return false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::uint32_t v : p.voxels) centre += grid.centroid(v);
  centre /= double(p.voxels.size());
  const Eigen::Vector3d& s = dominantSensor(grid, p, sensors);
  const double d = std::abs(p.model.signedDistance(s));
  return d < threshold || d < std::sin(3 * kDeg) * (s - centre).norm();
}

}  // namespace

const Eigen::Vector3d& dominantSensor(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors) {
  std::vector<std::size_t> count(sensors.size(), 0);
  for (std::uint32_t v : p.voxels) ++count[viewOf(grid, v, sensors)];
  return sensors[static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin())];
}

// Why: a surface seen at 82 deg or more stretches the sensor's pattern more
// than sevenfold; structured light and active stereo lose it (the simulator
// returns nothing past 81 deg), so what lies there is made by the sensor: the
// correlation window averages the disparity across a depth edge into a ramp
// along the rays, as narrow in the image as the window. A real table seen that
// flat is wide in the image and stays.
bool isEdgeOnStrip(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors,
                   const ViewArtefactParams& params) {
  if (p.voxels.size() < 3 || sensors.empty()) return false;
  const Eigen::Vector3d& s = dominantSensor(grid, p, sensors);
  std::vector<Eigen::Vector3d> own;
  for (std::uint32_t v : p.voxels)
    if (&sensors[viewOf(grid, v, sensors)] == &s) own.push_back(grid.centroid(v));
  const double maxCos = std::cos(82 * kDeg);
  std::size_t edgeOn = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& c : own) {
    edgeOn += std::abs(p.model.normal.dot((c - s).normalized())) < maxCos;
    centre += c;
  }
  if (edgeOn * 2 <= own.size()) return false;
  centre /= double(own.size());
  // Its long axis, and across it as seen from the sensor.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& c : own) cov += (c - centre) * (c - centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d ray = (centre - s).normalized();
  const Eigen::Vector3d across = eig.eigenvectors().col(2).cross(ray).normalized();
  std::vector<double> angle;
  angle.reserve(own.size());
  for (const auto& c : own) angle.push_back(std::asin(std::clamp((c - s).normalized().dot(across), -1.0, 1.0)));
  std::sort(angle.begin(), angle.end());
  const double width = angle[angle.size() * 95 / 100] - angle[angle.size() * 5 / 100];
  // The widest correlation window (31 px) and a voxel on each side.
  const double range = (centre - s).norm();
  return width < (32 * params.spacing + 2 * params.voxel) / range;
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
