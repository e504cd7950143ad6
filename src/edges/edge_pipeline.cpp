#include "edges/edge_pipeline.h"

#include <algorithm>
#include <map>

#include "core/errors.h"
#include "core/stage_timer.h"
#include "edges/corners.h"
#include "edges/intersection_lines.h"
#include "edges/passthrough.h"
#include "edges/plane_extraction.h"
#include "edges/plane_merge.h"
#include "edges/point_assignment.h"

namespace seamline::edges {

Eigen::Vector3d viewpointFor(const PointCloud& cloud, const ViewpointParams& params) {
  return params.from_file ? Eigen::Vector3d(cloud.sensor_origin.cast<double>()) : params.position;
}

namespace {

// Largest first; the id is the position, and lines keep pointing at the right planes.
void numberPlanes(std::vector<Plane>& planes) {
  std::stable_sort(planes.begin(), planes.end(),
                   [](const Plane& a, const Plane& b) { return a.inliers.size() > b.inliers.size(); });
  for (std::size_t i = 0; i < planes.size(); ++i) planes[i].id = static_cast<int>(i);
}

void numberLines(std::vector<EdgeLine>& lines) {
  // Concave lines (weld candidates) first, then by length.
  std::stable_sort(lines.begin(), lines.end(), [](const EdgeLine& a, const EdgeLine& b) {
    if (a.concave != b.concave) return a.concave;
    return a.length() > b.length();
  });
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i].id = static_cast<int>(i);
}

}  // namespace

void rerunEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, EdgeStage from, EdgeResult& r,
                       Progress* progress) {
  StageTimer timer;
  std::map<std::string, double> kept;
  for (const auto& [name, ms] : r.timings_ms) kept[name] = ms;
  r.timings_ms.clear();
  auto lap = [&](const std::string& name) { r.timings_ms.emplace_back(name, timer.lap(name)); };
  auto reuse = [&](const std::string& name) {
    if (kept.count(name)) r.timings_ms.emplace_back(name, kept[name]);
  };

  if (from <= EdgeStage::PassThrough) {
    reportProgress(progress, 0.0, "pass-through");
    r.viewpoint = viewpointFor(cloud, config.viewpoint);
    r.kept = passThrough(cloud, config.passthrough, r.viewpoint);
    lap("passthrough");
  } else {
    reuse("passthrough");
  }
  if (from <= EdgeStage::Planes) {
    reportProgress(progress, 0.0, "voxel grid");
    r.grid = VoxelGrid(cloud, r.kept, config.planes.voxel_size);
    lap("voxel_grid");
    r.raw_planes = extractPlanes(r.grid, config.planes, config.outliers, progress);
    orientPlanes(r.grid, r.raw_planes, r.viewpoint, 2 * config.adjacency.near_distance);
    lap("planes");
    if (r.raw_planes.empty())
      throw Error("no plane found: " + std::to_string(r.kept.size()) +
                  " points are too few or too scattered for a plane of planes.min_area " +
                  std::to_string(config.planes.min_area) + " m^2");
  } else {
    reuse("voxel_grid");
    reuse("planes");
  }
  if (from <= EdgeStage::Merge) {
    r.planes = mergePlanes(r.grid, r.raw_planes, config.merge);
    lap("merge");
  } else {
    reuse("merge");
  }
  if (from <= EdgeStage::Points) {
    assignPoints(cloud, r.kept, r.grid, r.planes, config.planes.distance_threshold, 1);
    numberPlanes(r.planes);
    lap("inliers");
  } else {
    reuse("inliers");
  }
  if (from <= EdgeStage::Lines) {
    r.lines = findLines(cloud, r.grid, r.planes, config.adjacency, config.lines, progress);
    r.lines = suppressDuplicateLines(std::move(r.lines), config.lines);
    numberLines(r.lines);
    lap("lines");
  } else {
    reuse("lines");
  }
  r.corners = findCorners(r.planes, r.lines, config.corners);
  snapLinesToCorners(r.lines, r.corners, config.adjacency.near_distance);
  lap("corners");
  r.total_ms = 0;
  for (const auto& t : r.timings_ms) r.total_ms += t.second;
  reportProgress(progress, 1.0, "done");
}

EdgeResult runEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, Progress* progress) {
  EdgeResult r;
  rerunEdgePipeline(cloud, config, EdgeStage::PassThrough, r, progress);
  return r;
}

}  // namespace seamline::edges
