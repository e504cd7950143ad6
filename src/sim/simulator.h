#pragma once
// Ray-casts a mock-up through a pinhole camera with a sensor noise model into
// an organized cloud in the sensor frame, with the true edges in that frame.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "sim/scenes.h"

namespace seamline::sim {

struct Camera {
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();  // columns: camera x, y, z

  Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const { return world_from_camera.transpose() * (world - eye); }
};

// A true edge in the sensor frame; p0-p1 is the part the camera sees (the
// longest visible run), full_p0-full_p1 the whole edge.
struct TruthEdge {
  Eigen::Vector3d p0, p1, full_p0, full_p1;
  bool concave = true;
  bool seam = true;
  double visible_fraction = 0;
  JointKind joint = JointKind::Fillet;
  double gap = 0, high_low = 0, weld_metal = 0;  // m
  int tacks = 0;
};

// A curved seam in the sensor frame: every millimetre, and whether the camera
// sees both surfaces there.
struct TruthCurve {
  std::vector<Eigen::Vector3d> points;
  std::vector<bool> visible;
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  double radius = 0;
  double visibleFraction() const {
    std::size_t n = 0;
    for (bool v : visible) n += v;
    return visible.empty() ? 0.0 : double(n) / double(visible.size());
  }
};

struct TruthCorner {
  Eigen::Vector3d point;
  bool visible = false;
};

struct Truth {
  std::string scene;
  std::string frame = "sensor";  // "world" for captures from several poses
  std::vector<TruthEdge> edges;
  std::vector<TruthCurve> curves;
  std::vector<TruthCorner> corners;
  std::vector<std::vector<Eigen::Vector3d>> paths;  // marker centrelines, sensor frame
};

struct SimOutput {
  PointCloud cloud;  // organized, sensor frame, NaN where nothing returned
  Truth truth;
  Camera camera;
};

Camera makeCamera(const SimParams& params, const Scene& scene);
SimOutput simulate(const std::string& scene_name, const SimParams& params);
// The same from a given camera (its pose and intrinsics; the virtual robot's).
SimOutput simulate(const Scene& scene, const SimParams& params, const Camera& camera);

// The pieces of simulate(), for captures from several poses (multi_view.h):
// the organized cloud of one camera in its frame, the truth of what any of the
// cameras sees in the world frame, and that truth in one camera's frame.
PointCloud renderCloud(const Scene& scene, const Camera& camera, const SimParams& params);
Truth truthFor(const Scene& scene, const std::vector<Camera>& cameras);
Truth truthInCamera(Truth truth, const Camera& camera);

// The truth file: "# seamline truth v1", then rows
// "edge x0 y0 z0 x1 y1 z1 concave seam visible_fraction [joint gap high_low
// weld_metal tacks]" (the bracketed columns optional when read), "corner x y z visible"
// "path K x y z" (point of marker centreline K, every 0.5 mm), and for curved
// seams "cylinder K cx cy cz ax ay az radius" then "curve K x y z visible"
// (every millimetre).
void writeTruthFile(const Truth& truth, const std::string& path);
std::string formatTruthFile(const Truth& truth);
Truth readTruthFile(const std::string& path);

}  // namespace seamline::sim
