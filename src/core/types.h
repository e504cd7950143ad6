#pragma once
// Plain data types shared by every module. Units: metres, radians.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <vector>

namespace seamline {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// A point cloud in the sensor frame (x right, y down, z forward for a camera).
// Organized clouds (height > 1) keep one entry per pixel, row-major, with NaN
// coordinates where the sensor returned nothing, so image neighbourhoods survive.
struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colors;  // empty, or one per point
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();
  // The sensor's orientation in the cloud's frame (the PCD VIEWPOINT's
  // quaternion); only written and read back: free-space sides need the origin.
  Eigen::Quaternionf sensor_orientation = Eigen::Quaternionf::Identity();
  // Several clouds concatenated (step 1 of the edge method) keep each one's
  // sensor: view k saw the points from views[k].begin up to the next view's
  // begin. Empty: every point was seen from sensor_origin.
  struct View {
    std::uint32_t begin = 0;
    Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  };
  std::vector<View> views;
  // The points are in the robot base, not a sensor's frame (merge's output,
  // marked "# frame: robot" in its PCD): no calibration is to be applied.
  bool robot_frame = false;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasColor() const { return !colors.empty() && colors.size() == points.size(); }
  bool isOrganized() const { return height > 1; }
};

inline bool isFinite(const Eigen::Vector3f& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// s R p + t: the sensor-to-robot map of the calibration (Horn's method).
struct SimilarityTransform {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
  Eigen::Vector3d applyToDirection(const Eigen::Vector3d& v) const { return rotation * v; }
  SimilarityTransform inverse() const {
    SimilarityTransform inv;
    inv.scale = 1.0 / scale;
    inv.rotation = rotation.transpose();
    inv.translation = -(inv.scale * (inv.rotation * translation));
    return inv;
  }
};

}  // namespace seamline
