#include "edges/edge_pipeline.h"

#include <algorithm>
#include <map>

#include "core/cloud_checks.h"
#include "core/errors.h"
#include "core/stage_timer.h"
#include "edges/cloud_scale.h"
#include "edges/corners.h"
#include "edges/cylinders.h"
#include "edges/intersection_lines.h"
#include "edges/joint_classify.h"
#include "edges/line_identity.h"
#include "edges/passthrough.h"
#include "edges/plane_extraction.h"
#include "edges/plane_merge.h"
#include "edges/plate_joints.h"
#include "edges/plate_split.h"
#include "edges/point_assignment.h"
#include "edges/root_fill.h"

namespace seamline::edges {

Eigen::Vector3d viewpointFor(const PointCloud& cloud, const ViewpointParams& params) {
  return params.from_file ? Eigen::Vector3d(cloud.sensor_origin.cast<double>()) : params.position;
}

std::vector<PointCloud::View> viewpointsFor(const PointCloud& cloud, const ViewpointParams& params) {
  if (!params.from_file) return {PointCloud::View{0, params.position.cast<float>()}};
  if (cloud.views.empty()) return {PointCloud::View{0, cloud.sensor_origin}};
  return cloud.views;
}

bool sidesFromData(const std::vector<PointCloud::View>& views, const ViewpointParams& params, const CloudScale& scale,
                   const VoxelGrid& grid, const std::vector<Plane>& planes, double on_plane_distance) {
  if (!params.from_file) return params.position.isZero();
  for (const auto& v : views)
    if (!v.origin.isZero()) return false;
  // The file says the origin. A sensor sees its points from outside them: an
  // origin inside the box of the central 98 % of the points, on a big plane, or
  // under the table the parts stand on is a world frame's origin, not the sensor.
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  if ((o.array() >= scale.lo.array()).all() && (o.array() <= scale.hi.array()).all()) return true;
  // A big plane through it (a table with the origin on it); a small one is the
  // scan's own geometry (a line scanner's profile lies in a plane through it).
  std::size_t total = 0;
  for (const auto& p : planes) total += p.voxels.size();
  for (const auto& p : planes)
    if (std::abs(p.model.signedDistance(o)) <= on_plane_distance && p.voxels.size() * 10 >= total) return true;
  // The parts stand on the biggest plane, on the side the sensor saw them from:
  // an origin on its other side would see them through it.
  if (planes.empty()) return false;
  const Plane* support = &planes.front();
  for (const auto& p : planes)
    if (p.voxels.size() > support->voxels.size()) support = &p;
  double front = 0, back = 0;
  for (const auto& p : planes) {
    if (&p == support) continue;
    for (std::uint32_t v : p.voxels) {
      const double d = support->model.signedDistance(grid.centroid(v));
      if (d > on_plane_distance) front += grid.count(v);
      else if (d < -on_plane_distance) back += grid.count(v);
    }
  }
  const double side = support->model.signedDistance(o);
  return (side > 0 && back > 2 * front) || (side < 0 && front > 2 * back);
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

// Several captures, each with its own sensor (not all at the origin: a world
// frame's files carry the origin): the first cloud index of each, for a voxel
// grid split by capture. Empty otherwise.
std::vector<std::uint32_t> captureBegins(const PointCloud& cloud, const ViewpointParams& params) {
  if (!params.from_file || cloud.views.size() < 2) return {};
  bool located = false;
  for (const auto& v : cloud.views) located = located || !v.origin.isZero();
  if (!located) return {};
  std::vector<std::uint32_t> begins;
  for (const auto& v : cloud.views) begins.push_back(v.begin);
  return begins;
}

// Seen from its voxels, the plane points at the sensor of the capture that
// holds most of them (within 3 deg, or the threshold): a fan of that capture's
// flying pixels, along its rays past a depth edge.
bool throughOwnSensor(const VoxelGrid& grid, const Plane& p, const ViewSensors& sensors, double threshold) {
  std::vector<std::size_t> count(sensors.size(), 0);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (std::uint32_t v : p.voxels) {
    ++count[std::min<std::size_t>(grid.view(v), sensors.size() - 1)];
    centre += grid.centroid(v);
  }
  if (p.voxels.empty()) return false;
  centre /= double(p.voxels.size());
  const std::size_t w = static_cast<std::size_t>(std::max_element(count.begin(), count.end()) - count.begin());
  const double d = std::abs(p.model.signedDistance(sensors[w]));
  return d < threshold || d < std::sin(3 * M_PI / 180) * (sensors[w] - centre).norm();
}

ViewSensors sensorsOf(const std::vector<PointCloud::View>& views) {
  ViewSensors s;
  for (const auto& v : views) s.push_back(v.origin.cast<double>());
  return s;
}

// The weld metal's floor is the sensor's own rounding of a sharp corner: two
// scan lines, two and a half times the planes' noise, at least 3 mm; its steps
// along a seam hold two scan lines, at least 5 mm.
LineContext lineContext(const EdgeConfig& rc, const CloudScale& scale, const std::vector<Plane>& planes,
                        const std::vector<std::uint32_t>* kept, const ViewSensors* sensors) {
  std::vector<std::pair<double, std::size_t>> rms;
  std::size_t total = 0;
  for (const auto& p : planes) {
    rms.emplace_back(p.rms, p.inliers.size());
    total += p.inliers.size();
  }
  std::sort(rms.begin(), rms.end());
  double median = 0;
  std::size_t seen = 0;
  for (const auto& [r, n] : rms)
    if (2 * (seen += n) >= total) {
      median = r;
      break;
    }
  LineContext c;
  c.kept = kept;
  c.sensors = sensors;
  c.threshold = rc.planes.distance_threshold;
  c.max_fill = rc.adjacency.max_fill;
  c.floor = std::max({0.003, 2 * scale.line_spacing, 2.5 * median});
  c.bin = std::max(0.005, 2 * scale.line_spacing);
  return c;
}

// Overall progress per stage (measured shares of a 307 k-point run, rounded).
constexpr double kPassThroughEnd = 0.02, kGridEnd = 0.15, kPlanesEnd = 0.70, kMergeEnd = 0.75,
                 kPointsEnd = 0.90, kLinesEnd = 0.98;

}  // namespace

void rerunEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, EdgeStage from, EdgeResult& r,
                       Progress* progress) {
  if (from == EdgeStage::None && r.complete) return;
  if (!r.complete) from = EdgeStage::PassThrough;
  StageTimer timer;
  std::map<std::string, double> previousMs(r.timings_ms.begin(), r.timings_ms.end());
  std::vector<std::pair<std::string, double>> timings;
  auto lap = [&](const char* name) { timings.emplace_back(name, timer.lap(name)); };
  auto reuse = [&](const char* name) {
    const auto it = previousMs.find(name);
    if (it != previousMs.end()) timings.emplace_back(name, it->second);
  };

  // Every stage writes into locals and reads its input from them or, when that
  // stage is not re-run, from `r`; `r` changes only in the commit at the end.
  Eigen::Vector3d viewpoint = r.viewpoint;
  std::shared_ptr<const std::vector<std::uint32_t>> kept = r.kept;
  CloudScale scale = r.scale;
  if (from <= EdgeStage::PassThrough) {
    Progress::Span span(progress, 0.0, kPassThroughEnd, "pass-through");
    viewpoint = viewpointFor(cloud, config.viewpoint);
    kept = std::make_shared<const std::vector<std::uint32_t>>(
        passThrough(cloud, config.passthrough, viewpoint, progress));
    lap("passthrough");
    // A fixed seed: the scale is a measurement of the cloud, not a choice of
    // planes.seed (which a re-run from the planes stage may change).
    scale = estimateScale(cloud, *kept, 1);
    lap("scale");
  } else {
    reuse("passthrough");
    reuse("scale");
  }
  // Every stage reads the parameters with the derived values filled in; they
  // depend on the config and on `scale` (a pass-through output) only.
  const EdgeConfig rc = resolvedConfig(config, scale);
  const DerivedParams derived = deriveParams(config, scale);

  std::shared_ptr<const VoxelGrid> grid = r.grid;
  std::vector<Plane> raw;
  const std::vector<Plane>* rawIn = &r.raw_planes;
  bool sidesData = r.sides_from_data;
  if (from <= EdgeStage::Planes) {
    {
      Progress::Span span(progress, kPassThroughEnd, kGridEnd, "voxel grid");
      // The grid keys its cells relative to the first kept point, 21 bits per axis.
      checkCellRange(cloud, kept.get(), cloud.points[kept->front()].cast<double>(), rc.planes.voxel_size,
                     "planes.voxel_size");
      const std::vector<std::uint32_t> begins = captureBegins(cloud, config.viewpoint);
      grid = std::make_shared<const VoxelGrid>(cloud, *kept, rc.planes.voxel_size, progress,
                                               begins.empty() ? nullptr : &begins);
      lap("voxel_grid");
    }
    Progress::Span span(progress, kGridEnd, kPlanesEnd, "planes");
    const std::vector<PointCloud::View> views = viewpointsFor(cloud, config.viewpoint);
    const ViewSensors sensors = sensorsOf(views);
    raw = extractPlanes(*grid, rc.planes, rc.outliers, progress, &sensors);
    const double onPlane = 2 * rc.adjacency.near_distance;
    sidesData = sidesFromData(views, config.viewpoint, scale, *grid, raw, onPlane);
    if (sidesData) {
      orientPlanesFromData(*grid, raw, rc.adjacency.near_distance, rc.planes.distance_threshold);
    } else {
      // A sensor cannot see a surface edge-on: a plane through its one viewpoint
      // is made by the scan itself (one scan line of a line scanner, a fan of
      // flying pixels along a row), not by the part.
      if (views.size() == 1)
        raw.erase(std::remove_if(raw.begin(), raw.end(),
                                 [&](const Plane& p) {
                                   return std::abs(p.model.signedDistance(views.front().origin.cast<double>())) <
                                          rc.planes.distance_threshold;
                                 }),
                  raw.end());
      else if (grid->splitByView())
        // Captures with voxels of their own: a plane through the sensor of the
        // capture that holds most of it is that capture's fan of flying pixels.
        raw.erase(std::remove_if(raw.begin(), raw.end(),
                                 [&](const Plane& p) {
                                   return throughOwnSensor(*grid, p, sensors, rc.planes.distance_threshold);
                                 }),
                  raw.end());
      orientPlanesByViews(*grid, *kept, raw, views, onPlane);
    }
    rawIn = &raw;
    lap("planes");
    if (raw.empty())
      throw Error("no plane found: " + std::to_string(kept->size()) +
                  " points are too few or too scattered for a plane of planes.min_area " +
                  std::to_string(config.planes.min_area) + " m^2");
  } else {
    reuse("voxel_grid");
    reuse("planes");
  }

  std::vector<Plane> merged;
  const std::vector<Plane>* mergedIn = &r.merged_planes;
  if (from <= EdgeStage::Merge) {
    Progress::Span span(progress, kPlanesEnd, kMergeEnd, "merge");
    merged = mergePlanes(*grid, *rawIn, rc.merge);
    mergedIn = &merged;
    lap("merge");
  } else {
    reuse("merge");
  }

  std::vector<Plane> planes;
  const std::vector<Plane>* planesIn = &r.planes;
  std::vector<FoundCylinder> cylinders;
  std::vector<EdgeCurve> curves;
  if (from <= EdgeStage::Points) {
    Progress::Span span(progress, kMergeEnd, kPointsEnd, "inliers");
    planes = *mergedIn;
    const double thr = rc.planes.distance_threshold;
    // Before the points are assigned: a plane that is a strip of a pipe goes to it.
    // One sensor position to tell a pipe's outside from a rounded inside edge;
    // clouds without one (world frames, several views) skip that test.
    const std::vector<PointCloud::View> views = viewpointsFor(cloud, config.viewpoint);
    const Eigen::Vector3d sensor = views.front().origin.cast<double>();
    const bool oneSensor = views.size() == 1 && !sidesData;
    cylinders = findCylinders(cloud, *kept, *grid, planes, rc.cylinders, thr, oneSensor ? &sensor : nullptr, progress);
    lap("cylinders");
    // Weld metal and root radii in the corners of two planes: neither planes
    // nor pipes, and their points join no plane.
    const FillParams fill{rc.adjacency.max_fill, thr, rc.lines.min_plane_angle_deg, rc.adjacency.min_points};
    std::vector<std::uint32_t> fillVoxels = removeRootFillCylinders(*grid, planes, cylinders, fill);
    const std::vector<std::uint32_t> fillPlanes = removeRootFillPlanes(*grid, planes, fill);
    fillVoxels.insert(fillVoxels.end(), fillPlanes.begin(), fillPlanes.end());
    lap("root_fill");
    assignPoints(cloud, *kept, *grid, planes, thr, 1, progress, &fillVoxels);
    lap("inliers");
    // Plates side by side in one plane: the gap cuts it, each plate is a plane.
    PlateSplitParams split;
    split.max_opening = rc.lines.max_root_opening;
    split.threshold = thr;
    split.min_area = rc.planes.min_area;
    split.min_length = rc.lines.min_length;
    split.cell = std::max(0.001, 1.5 * scale.line_spacing);
    splitPlates(cloud, *grid, planes, split);
    numberPlanes(planes);
    planesIn = &planes;
    lap("plates");
    // Gaps of three voxels (or scan lines) are bridged and a curve is at least
    // four samples long: not the lines.* keys, which re-run from the lines stage.
    const double curveGap = std::max(3 * rc.planes.voxel_size, 3 * scale.line_spacing);
    curves = findCurves(*grid, planes, cylinders, rc.cylinders.curve_step, rc.adjacency.near_distance, curveGap,
                        4 * rc.cylinders.curve_step, thr);
    lap("curves");
  } else {
    reuse("cylinders");
    reuse("root_fill");
    reuse("inliers");
    reuse("plates");
    reuse("curves");
  }

  std::vector<EdgeLine> candidates;
  const std::vector<EdgeLine>* candidatesIn = &r.candidate_lines;
  int nextUid = r.next_line_uid;
  if (from <= EdgeStage::Lines) {
    Progress::Span span(progress, kPointsEnd, kLinesEnd, "lines");
    const std::vector<PointCloud::View> views = viewpointsFor(cloud, config.viewpoint);
    const ViewSensors sensors = sensorsOf(views);
    const LineContext context = lineContext(rc, scale, *planesIn, kept.get(), &sensors);
    candidates = findLines(cloud, *grid, *planesIn, rc.adjacency, rc.lines, progress, &context);
    // Butt and lap seams between parallel plates side by side.
    PlateJointParams pj;
    pj.max_opening = rc.lines.max_root_opening;
    pj.lap_min_step = rc.lines.lap_min_step;
    pj.max_step = rc.lines.lap_max_step;
    pj.min_length = rc.lines.min_length;
    pj.max_gap = rc.lines.max_gap;
    pj.min_points = rc.adjacency.min_points;
    std::vector<EdgeLine> plateLines = findPlateJoints(cloud, *kept, *grid, *planesIn, pj);
    mergeLapDuplicates(candidates, plateLines, rc.lines.duplicate_distance, rc.lines.duplicate_angle_deg);
    candidates.insert(candidates.end(), plateLines.begin(), plateLines.end());
    candidates = suppressDuplicateLines(std::move(candidates), rc.lines, planesIn);
    numberLines(candidates);
    if (r.complete) {
      carryLineUids(r.candidate_lines, r.planes, candidates, *planesIn, LineMatchParams{}, nextUid);
    } else {
      nextUid = 0;
      for (auto& l : candidates) l.uid = nextUid++;
    }
    candidatesIn = &candidates;
    lap("lines");
  } else {
    reuse("lines");
  }

  Progress::Span span(progress, kLinesEnd, 1.0, "corners");
  std::vector<Corner> corners = findCorners(*planesIn, *candidatesIn, rc.corners);
  std::vector<EdgeLine> lines = *candidatesIn;
  snapLinesToCorners(lines, corners, rc.adjacency.near_distance);
  // Both ends of a short line can snap to one corner (sparse scans, big voxels):
  // what is left is no seam.
  lines.erase(std::remove_if(lines.begin(), lines.end(),
                             [&](const EdgeLine& l) { return l.length() < rc.lines.min_length; }),
              lines.end());
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i].id = static_cast<int>(i);
  ClassifyParams cp;
  cp.lap_min_step = rc.lines.lap_min_step;
  cp.lap_max_step = rc.lines.lap_max_step;
  cp.threshold = rc.planes.distance_threshold;
  cp.min_points = rc.adjacency.min_points;
  classifyJoints(lines, *planesIn, corners, cp);
  lap("corners");
  reportProgress(progress, 1.0, "done");

  // Commit: moves only, none of which throws.
  if (from <= EdgeStage::PassThrough) {
    r.viewpoint = viewpoint;
    r.kept = std::move(kept);
    r.scale = scale;
  }
  if (from <= EdgeStage::Planes) {
    r.grid = std::move(grid);
    r.raw_planes = std::move(raw);
    r.sides_from_data = sidesData;
  }
  r.derived = derived;
  if (from <= EdgeStage::Merge) r.merged_planes = std::move(merged);
  if (from <= EdgeStage::Points) {
    r.planes = std::move(planes);
    r.cylinders = std::move(cylinders);
    r.curves = std::move(curves);
  }
  if (from <= EdgeStage::Lines) r.candidate_lines = std::move(candidates);
  r.next_line_uid = nextUid;
  r.lines = std::move(lines);
  r.corners = std::move(corners);
  r.timings_ms = std::move(timings);
  r.total_ms = 0;
  for (const auto& t : r.timings_ms) r.total_ms += t.second;
  r.complete = true;
}

EdgeResult runEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, Progress* progress) {
  EdgeResult r;
  rerunEdgePipeline(cloud, config, EdgeStage::PassThrough, r, progress);
  return r;
}

}  // namespace seamline::edges
