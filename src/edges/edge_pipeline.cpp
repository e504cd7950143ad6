#include "edges/edge_pipeline.h"

#include <algorithm>
#include <initializer_list>
#include <map>
#include <memory>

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
#include "edges/view_artefacts.h"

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
      if (d > on_plane_distance)
        front += grid.count(v);
      else if (d < -on_plane_distance)
        back += grid.count(v);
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

ViewSensors sensorsOf(const std::vector<PointCloud::View>& views) {
  ViewSensors s;
  for (const auto& v : views) s.push_back(v.origin.cast<double>());
  return s;
}

// The weld metal's floor is the sensor's own rounding of a sharp corner: two
// scan lines, two and a half times the planes' noise, at least 3 mm; its steps
// along a seam hold two scan lines, at least 5 mm.
LineContext lineContext(const EdgeConfig& rc, const CloudScale& scale, const std::vector<Plane>& planes,
                        const CompactIndices* kept, const ViewSensors* sensors) {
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
constexpr double kPassThroughEnd = 0.02, kGridEnd = 0.15, kPlanesEnd = 0.70, kMergeEnd = 0.75, kPointsEnd = 0.90,
                 kLinesEnd = 0.98;

// The stage timings of one (re-)run: a stage that runs gets its lap, one that
// is not re-run keeps the time it took before.
class StageLog {
 public:
  explicit StageLog(const std::vector<std::pair<std::string, double>>& previous)
      : previous_(previous.begin(), previous.end()) {}
  void lap(const char* name) { timings_.emplace_back(name, timer_.lap(name)); }
  void reuse(std::initializer_list<const char*> names) {
    for (const char* name : names) {
      const auto it = previous_.find(name);
      if (it != previous_.end()) timings_.emplace_back(name, it->second);
    }
  }
  std::vector<std::pair<std::string, double>> take() { return std::move(timings_); }

 private:
  StageTimer timer_;
  std::map<std::string, double> previous_;
  std::vector<std::pair<std::string, double>> timings_;
};

struct PlanesOut {
  std::shared_ptr<const VoxelGrid> grid;
  std::vector<Plane> raw;
  bool sides_from_data = false;
};

PlanesOut planesStage(const PointCloud& cloud, const EdgeConfig& config, const EdgeConfig& rc, const CloudScale& scale,
                      const CompactIndices& kept, StageLog& log, Progress* progress) {
  PlanesOut out;
  {
    Progress::Span span(progress, kPassThroughEnd, kGridEnd, "voxel grid");
    // The grid keys its cells relative to the first kept point, 21 bits per axis.
    Eigen::Vector3f lo = cloud.points[kept.front()], hi = lo;
    for (std::uint32_t i : kept) {
      lo = lo.cwiseMin(cloud.points[i]);
      hi = hi.cwiseMax(cloud.points[i]);
    }
    checkCellRange(lo, hi, cloud.points[kept.front()].cast<double>(), rc.planes.voxel_size, "planes.voxel_size");
    const std::vector<std::uint32_t> begins = captureBegins(cloud, config.viewpoint);
    out.grid = std::make_shared<const VoxelGrid>(cloud, kept, rc.planes.voxel_size, progress,
                                                 begins.empty() ? nullptr : &begins);
    log.lap("voxel_grid");
  }
  Progress::Span span(progress, kGridEnd, kPlanesEnd, "planes");
  const VoxelGrid& grid = *out.grid;
  const std::vector<PointCloud::View> views = viewpointsFor(cloud, config.viewpoint);
  const ViewSensors sensors = sensorsOf(views);
  out.raw = extractPlanes(grid, rc.planes, rc.outliers, progress, &sensors);
  const double onPlane = 2 * rc.adjacency.near_distance;
  out.sides_from_data = sidesFromData(views, config.viewpoint, scale, grid, out.raw, onPlane);
  if (out.sides_from_data) {
    orientPlanesFromData(grid, out.raw, rc.adjacency.near_distance, rc.planes.distance_threshold);
  } else {
    dropSensorArtefactPlanes(out.raw, grid, sensors,
                             {rc.planes.distance_threshold, samplePitch(grid, sensors, scale.spacing)});
    orientPlanesByViews(grid, kept, out.raw, views, onPlane);
  }
  log.lap("planes");
  if (out.raw.empty())
    throw Error("no plane found: " + std::to_string(kept.size()) +
                " points are too few or too scattered for a plane of planes.min_area " +
                std::to_string(config.planes.min_area) + " m^2");
  return out;
}

struct PointsOut {
  std::vector<Plane> planes;
  std::vector<FoundCylinder> cylinders;
  std::vector<EdgeCurve> curves;
};

PointsOut pointsStage(const PointCloud& cloud, const EdgeConfig& config, const EdgeConfig& rc, const CloudScale& scale,
                      const CompactIndices& kept, const VoxelGrid& grid, const std::vector<Plane>& merged,
                      bool sidesData, StageLog& log, Progress* progress) {
  PointsOut out;
  out.planes = merged;
  std::vector<Plane>& planes = out.planes;
  const double thr = rc.planes.distance_threshold;
  const std::vector<PointCloud::View> views = viewpointsFor(cloud, config.viewpoint);
  // Merged planes that the sensors see through are strips RANSAC joined.
  if (!sidesData) dropSeenThroughPlanes(planes, grid, sensorsOf(views), {thr, 0});
  log.lap("seen_through");
  // Before the points are assigned: a plane that is a strip of a pipe goes to it.
  // One sensor position to tell a pipe's outside from a rounded inside edge;
  // clouds without one (world frames, several views) skip that test.
  const Eigen::Vector3d sensor = views.front().origin.cast<double>();
  const bool oneSensor = views.size() == 1 && !sidesData;
  out.cylinders = findCylinders(cloud, kept, grid, planes, rc.cylinders, thr, oneSensor ? &sensor : nullptr, progress);
  log.lap("cylinders");
  // Weld metal and root radii in the corners of two planes: neither planes
  // nor pipes, and their points join no plane.
  const FillParams fill{rc.adjacency.max_fill, thr, rc.lines.min_plane_angle_deg, rc.adjacency.min_points};
  std::vector<std::uint32_t> fillVoxels = removeRootFillCylinders(grid, planes, out.cylinders, fill);
  const std::vector<std::uint32_t> fillPlanes = removeRootFillPlanes(grid, planes, fill);
  fillVoxels.insert(fillVoxels.end(), fillPlanes.begin(), fillPlanes.end());
  log.lap("root_fill");
  assignPoints(cloud, kept, grid, planes, thr, 1, progress, &fillVoxels);
  log.lap("inliers");
  // Plates side by side in one plane: the gap cuts it, each plate is a plane.
  PlateSplitParams split;
  split.max_opening = rc.lines.max_root_opening;
  split.threshold = thr;
  split.min_area = rc.planes.min_area;
  split.min_length = rc.lines.min_length;
  split.cell = std::max(0.001, 1.5 * scale.line_spacing);
  split.line_spacing = scale.line_spacing;
  splitPlates(cloud, grid, planes, split);
  numberPlanes(planes);
  log.lap("plates");
  // Gaps of three voxels (or scan lines) are bridged and a curve is at least
  // four samples long: not the lines.* keys, which re-run from the lines stage.
  const double curveGap = std::max(3 * rc.planes.voxel_size, 3 * scale.line_spacing);
  out.curves = findCurves(grid, planes, out.cylinders, rc.cylinders.curve_step, rc.adjacency.near_distance, curveGap,
                          4 * rc.cylinders.curve_step, thr);
  log.lap("curves");
  return out;
}

// Intersection lines of adjacent planes, and butt and lap seams between
// parallel plates side by side, without duplicates.
std::vector<EdgeLine> linesStage(const PointCloud& cloud, const EdgeConfig& config, const EdgeConfig& rc,
                                 const CloudScale& scale, const CompactIndices& kept, const VoxelGrid& grid,
                                 const std::vector<Plane>& planes, Progress* progress) {
  const std::vector<PointCloud::View> views = viewpointsFor(cloud, config.viewpoint);
  const ViewSensors sensors = sensorsOf(views);
  const LineContext context = lineContext(rc, scale, planes, &kept, &sensors);
  std::vector<EdgeLine> candidates = findLines(cloud, grid, planes, rc.adjacency, rc.lines, progress, &context);
  PlateJointParams pj;
  pj.max_opening = rc.lines.max_root_opening;
  pj.lap_min_step = rc.lines.lap_min_step;
  pj.max_step = rc.lines.lap_max_step;
  pj.min_length = rc.lines.min_length;
  pj.max_gap = rc.lines.max_gap;
  pj.min_points = rc.adjacency.min_points;
  std::vector<EdgeLine> plateLines = findPlateJoints(cloud, kept, grid, planes, pj);
  mergeLapDuplicates(candidates, plateLines, rc.lines.duplicate_distance, rc.lines.duplicate_angle_deg);
  candidates.insert(candidates.end(), plateLines.begin(), plateLines.end());
  candidates = suppressDuplicateLines(std::move(candidates), rc.lines, &planes);
  numberLines(candidates);
  return candidates;
}

// Corners, the lines snapped to them, and each seam's joint kind.
void cornersStage(const EdgeConfig& rc, const std::vector<Plane>& planes, const std::vector<EdgeLine>& candidates,
                  std::vector<Corner>& corners, std::vector<EdgeLine>& lines) {
  corners = findCorners(planes, candidates, rc.corners);
  lines = candidates;
  snapLinesToCorners(lines, corners, rc.adjacency.near_distance);
  // Both ends of a short line can snap to one corner (sparse scans, big voxels):
  // what is left is no seam.
  lines.erase(
      std::remove_if(lines.begin(), lines.end(), [&](const EdgeLine& l) { return l.length() < rc.lines.min_length; }),
      lines.end());
  for (std::size_t i = 0; i < lines.size(); ++i) lines[i].id = static_cast<int>(i);
  ClassifyParams cp;
  cp.lap_min_step = rc.lines.lap_min_step;
  cp.lap_max_step = rc.lines.lap_max_step;
  cp.threshold = rc.planes.distance_threshold;
  cp.min_points = rc.adjacency.min_points;
  classifyJoints(lines, planes, corners, cp);
}

// What one (re-)run computes; a stage that is not re-run leaves its part empty
// and the next stage reads that stage's output from the result instead.
struct RunOutputs {
  Eigen::Vector3d viewpoint;
  std::shared_ptr<const CompactIndices> kept;
  CloudScale scale;
  PlanesOut planes;
  std::vector<Plane> merged;
  PointsOut points;
  std::vector<EdgeLine> candidates;
  int next_uid = 0;
  std::vector<Corner> corners;
  std::vector<EdgeLine> lines;
};

void passThroughStage(const PointCloud& cloud, const EdgeConfig& config, RunOutputs& o, StageLog& log,
                      Progress* progress) {
  Progress::Span span(progress, 0.0, kPassThroughEnd, "pass-through");
  o.viewpoint = viewpointFor(cloud, config.viewpoint);
  o.kept = std::make_shared<const CompactIndices>(passThrough(cloud, config.passthrough, o.viewpoint, progress));
  log.lap("passthrough");
  // A fixed seed: the scale is a measurement of the cloud, not a choice of
  // planes.seed (which a re-run from the planes stage may change).
  o.scale = estimateScale(cloud, *o.kept, 1);
  log.lap("scale");
}

// Moves only, none of which throws.
void commit(RunOutputs& o, EdgeStage from, const DerivedParams& derived, StageLog& log, EdgeResult& r) {
  if (from <= EdgeStage::PassThrough) {
    r.viewpoint = o.viewpoint;
    r.kept_points = o.kept->size();
    r.scale = o.scale;
  }
  if (from <= EdgeStage::Planes) {
    // A new holder: the results this one was copied from keep theirs.
    r.voxels = o.planes.grid->size();
    r.rerun = std::make_shared<RerunData>(RerunData{std::move(o.kept), std::move(o.planes.grid)});
    r.raw_planes = std::move(o.planes.raw);
    r.sides_from_data = o.planes.sides_from_data;
  }
  r.derived = derived;
  if (from <= EdgeStage::Merge) r.merged_planes = std::move(o.merged);
  if (from <= EdgeStage::Points) {
    r.planes = std::move(o.points.planes);
    r.cylinders = std::move(o.points.cylinders);
    r.curves = std::move(o.points.curves);
  }
  if (from <= EdgeStage::Lines) r.candidate_lines = std::move(o.candidates);
  r.next_line_uid = o.next_uid;
  r.lines = std::move(o.lines);
  r.corners = std::move(o.corners);
  r.timings_ms = log.take();
  r.total_ms = 0;
  for (const auto& t : r.timings_ms) r.total_ms += t.second;
  r.complete = true;
}

}  // namespace

EdgeStage rerunStart(const EdgeResult& r, EdgeStage from) {
  if (!r.complete) return EdgeStage::PassThrough;
  // The corners stage reads the planes and the candidate lines only.
  if (from >= EdgeStage::Corners) return from;
  if (!r.rerun || !r.rerun->kept) return EdgeStage::PassThrough;
  if (!r.rerun->grid) return std::min(from, EdgeStage::Planes);
  return from;
}

std::size_t rerunDataBytes(const EdgeResult& r) {
  if (!r.rerun) return 0;
  return (r.rerun->kept ? r.rerun->kept->memoryBytes() : 0) + (r.rerun->grid ? r.rerun->grid->memoryBytes() : 0);
}

void dropRerunData(const EdgeResult& r) {
  if (r.rerun) r.rerun->drop();
}

void rerunEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, EdgeStage from, EdgeResult& r,
                       Progress* progress) {
  if (from == EdgeStage::None && r.complete) return;
  from = rerunStart(r, from);
  StageLog log(r.timings_ms);
  // Every stage writes into `o` and reads its input from it or, when that
  // stage is not re-run, from `r`; `r` changes only in the commit at the end.
  RunOutputs o;
  o.viewpoint = r.viewpoint;
  if (r.rerun) {
    o.kept = r.rerun->kept;
    o.planes.grid = r.rerun->grid;
  }
  o.scale = r.scale;
  o.planes.sides_from_data = r.sides_from_data;
  o.next_uid = r.next_line_uid;
  if (from <= EdgeStage::PassThrough)
    passThroughStage(cloud, config, o, log, progress);
  else
    log.reuse({"passthrough", "scale"});
  // Every stage reads the parameters with the derived values filled in; they
  // depend on the config and on `scale` (a pass-through output) only.
  const EdgeConfig rc = resolvedConfig(config, o.scale);
  const DerivedParams derived = deriveParams(config, o.scale);
  // Null after a drop when only the corners are re-run (rerunStart): read by
  // the stages before them only.
  const CompactIndices* kept = o.kept.get();

  const std::vector<Plane>* rawIn = &r.raw_planes;
  if (from <= EdgeStage::Planes) {
    o.planes = planesStage(cloud, config, rc, o.scale, *kept, log, progress);
    rawIn = &o.planes.raw;
  } else {
    log.reuse({"voxel_grid", "planes"});
  }
  const VoxelGrid* grid = o.planes.grid.get();

  const std::vector<Plane>* mergedIn = &r.merged_planes;
  if (from <= EdgeStage::Merge) {
    Progress::Span span(progress, kPlanesEnd, kMergeEnd, "merge");
    o.merged = mergePlanes(*grid, *rawIn, rc.merge);
    mergedIn = &o.merged;
    log.lap("merge");
  } else {
    log.reuse({"merge"});
  }

  const std::vector<Plane>* planesIn = &r.planes;
  if (from <= EdgeStage::Points) {
    Progress::Span span(progress, kMergeEnd, kPointsEnd, "inliers");
    o.points =
        pointsStage(cloud, config, rc, o.scale, *kept, *grid, *mergedIn, o.planes.sides_from_data, log, progress);
    planesIn = &o.points.planes;
  } else {
    log.reuse({"seen_through", "cylinders", "root_fill", "inliers", "plates", "curves"});
  }

  const std::vector<EdgeLine>* candidatesIn = &r.candidate_lines;
  if (from <= EdgeStage::Lines) {
    Progress::Span span(progress, kPointsEnd, kLinesEnd, "lines");
    o.candidates = linesStage(cloud, config, rc, o.scale, *kept, *grid, *planesIn, progress);
    if (r.complete) {
      carryLineUids(r.candidate_lines, r.planes, o.candidates, *planesIn, LineMatchParams{}, o.next_uid);
    } else {
      o.next_uid = 0;
      for (auto& l : o.candidates) l.uid = o.next_uid++;
    }
    candidatesIn = &o.candidates;
    log.lap("lines");
  } else {
    log.reuse({"lines"});
  }

  {
    Progress::Span span(progress, kLinesEnd, 1.0, "corners");
    cornersStage(rc, *planesIn, *candidatesIn, o.corners, o.lines);
    log.lap("corners");
    reportProgress(progress, 1.0, "done");
  }
  commit(o, from, derived, log, r);
}

EdgeResult runEdgePipeline(const PointCloud& cloud, const EdgeConfig& config, Progress* progress) {
  EdgeResult r;
  rerunEdgePipeline(cloud, config, EdgeStage::PassThrough, r, progress);
  return r;
}

}  // namespace seamline::edges
