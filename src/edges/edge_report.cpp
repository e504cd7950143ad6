#include "edges/edge_report.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

namespace seamline::edges {

namespace {

using json = nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3d mapPoint(const SimilarityTransform* t, const Eigen::Vector3d& p) { return t ? t->apply(p) : p; }
Eigen::Vector3d mapDir(const SimilarityTransform* t, const Eigen::Vector3d& v) {
  return t ? t->applyToDirection(v) : v;
}

}  // namespace

std::vector<CurvePath> curvePaths(const EdgeResult& result, const SimilarityTransform* robot) {
  std::vector<CurvePath> out;
  for (const auto& c : result.curves) {
    CurvePath p;
    p.id = c.id;
    for (const auto& q : c.points)
      p.points.push_back({mapPoint(robot, q.position), mapDir(robot, q.tangent), mapDir(robot, q.normal)});
    out.push_back(std::move(p));
  }
  return out;
}

double medianPlaneRms(const EdgeResult& result) {
  // Weighted by inliers: the big surfaces say what the sensor's noise is.
  std::vector<std::pair<double, std::size_t>> rms;
  std::size_t total = 0;
  for (const auto& p : result.planes) {
    rms.emplace_back(p.rms, p.inliers.size());
    total += p.inliers.size();
  }
  std::sort(rms.begin(), rms.end());
  std::size_t seen = 0;
  for (const auto& [r, n] : rms) {
    seen += n;
    if (2 * seen >= total) return r;
  }
  return 0;
}

std::string describeScale(const EdgeResult& r) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "sampling %.1f mm (%s %.1f mm), noise %.1f mm, plane rms %.1f mm; voxel %.1f mm, near %.1f mm, "
                "min points %d, max gap %.1f mm%s",
                1e3 * r.scale.spacing, r.scale.line_scanner ? "scan lines" : "across", 1e3 * r.scale.line_spacing,
                1e3 * r.scale.noise, 1e3 * medianPlaneRms(r), 1e3 * r.derived.voxel_size, 1e3 * r.derived.near_distance,
                r.derived.min_points, 1e3 * r.derived.max_gap,
                r.sides_from_data ? "; no viewpoint (world frame): sides from the data" : "");
  return buf;
}

std::string describeFitUp(const EdgeLine& l, double scale) {
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "seam %d: %s, gap %.1f mm, high-low %.1f mm, weld metal %.1f mm, %d tacks, confidence %.2f", l.id,
                enumName(l.joint), 1e3 * scale * l.fitup.gap, 1e3 * scale * l.fitup.high_low,
                1e3 * scale * l.fitup.weld_metal, l.fitup.tacks, l.confidence);
  return buf;
}

LinesFile toLinesFile(const EdgeResult& result, const SimilarityTransform* robot) {
  LinesFile f;
  f.frame = robot ? "robot" : "sensor";
  std::map<int, const Plane*> byId;
  for (const auto& p : result.planes) byId[p.id] = &p;
  for (const auto& l : result.lines) {
    LineRecord r;
    r.p0 = mapPoint(robot, l.p0);
    r.p1 = mapPoint(robot, l.p1);
    r.has_extra = true;
    r.id = l.id;
    r.normal0 = mapDir(robot, byId.at(l.planes[0])->model.normal);
    r.normal1 = mapDir(robot, byId.at(l.planes[1])->model.normal);
    r.concave = l.concave;
    r.comment = describeFitUp(l, robot ? robot->scale : 1.0);
    f.lines.push_back(r);
  }
  return f;
}

namespace {

// One plane; its box, in the robot's frame, is that of its inliers mapped there.
json planeJson(const Plane& p, const PointCloud& cloud, const SimilarityTransform* robot) {
  const Eigen::Vector3d n = mapDir(robot, p.model.normal);
  const Eigen::Vector3d c = mapPoint(robot, p.centroid);
  Eigen::Vector3d lo = p.min, hi = p.max;
  if (robot) {
    lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (std::uint32_t i : p.inliers) {
      const Eigen::Vector3d q = robot->apply(cloud.points[i].cast<double>());
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  return {{"id", p.id},         {"kind", "plane"}, {"normal", vec(n)}, {"d", -n.dot(c)}, {"inliers", p.inliers.size()},
          {"centroid", vec(c)}, {"min", vec(lo)},  {"max", vec(hi)},   {"area", p.area}, {"rms", p.rms}};
}

// One seam: its ends and planes, its joint kind, fit-up (m) and confidence.
json lineJson(const EdgeLine& l, const SimilarityTransform* robot) {
  const double scale = robot ? robot->scale : 1.0;
  const Eigen::Vector3d p0 = mapPoint(robot, l.p0), p1 = mapPoint(robot, l.p1);
  return {{"id", l.id},
          {"p0", vec(p0)},
          {"p1", vec(p1)},
          {"planes", json::array({l.planes[0], l.planes[1]})},
          {"angle_deg", l.angle_deg},
          {"concave", l.concave},
          {"length", (p1 - p0).norm()},
          {"joint", enumName(l.joint)},
          {"fitup",
           {{"gap", l.fitup.gap * scale},
            {"high_low", l.fitup.high_low * scale},
            {"weld_metal", l.fitup.weld_metal * scale},
            {"tacks", l.fitup.tacks}}},
          {"confidence", l.confidence}};
}

}  // namespace

std::string edgeReportJson(const EdgeResult& result, const PointCloud& cloud, const SimilarityTransform* robot,
                           const std::vector<std::pair<std::string, double>>& extra_timings) {
  json j;
  j["frame"] = robot ? "robot" : "sensor";
  json planes = json::array();
  for (const auto& p : result.planes) planes.push_back(planeJson(p, cloud, robot));
  j["planes"] = planes;
  json lines = json::array();
  for (const auto& l : result.lines) lines.push_back(lineJson(l, robot));
  j["lines"] = lines;
  json corners = json::array();
  for (const auto& c : result.corners)
    corners.push_back(
        {{"point", vec(mapPoint(robot, c.point))}, {"planes", json::array({c.planes[0], c.planes[1], c.planes[2]})}});
  j["corners"] = corners;
  json cylinders = json::array();
  for (const auto& c : result.cylinders)
    cylinders.push_back({{"id", c.id},
                         {"axis_point", vec(mapPoint(robot, c.model.point))},
                         {"axis", vec(mapDir(robot, c.model.axis))},
                         {"radius", c.model.radius * (robot ? robot->scale : 1.0)},
                         {"inliers", c.inliers.size()},
                         {"rms", c.rms}});
  j["cylinders"] = cylinders;
  json curves = json::array();
  for (const auto& c : result.curves) {
    json pts = json::array();
    for (const auto& q : c.points) pts.push_back(vec(mapPoint(robot, q.position)));
    curves.push_back({{"id", c.id},
                      {"kind", c.kind},
                      {"center", vec(mapPoint(robot, c.center))},
                      {"axis", vec(mapDir(robot, c.axis))},
                      {"radius", c.radius * (robot ? robot->scale : 1.0)},
                      {"planes", json::array({c.plane})},
                      {"cylinder", c.cylinder},
                      {"concave", c.concave},
                      {"length", c.length() * (robot ? robot->scale : 1.0)},
                      {"points", pts}});
  }
  j["curves"] = curves;
  json timings = json::object();
  for (const auto& [name, ms] : extra_timings) timings[name] = ms;
  for (const auto& [name, ms] : result.timings_ms) timings[name] = ms;
  timings["total"] = result.total_ms;
  j["timings_ms"] = timings;
  const CloudScale& sc = result.scale;
  j["scale"] = {{"spacing", sc.spacing},
                {"line_spacing", sc.line_spacing},
                {"noise", sc.noise},
                {"line_scanner", sc.line_scanner},
                {"samples", sc.samples},
                {"plane_rms", medianPlaneRms(result)},
                {"sides_from_data", result.sides_from_data},
                {"derived",
                 {{"voxel_size", result.derived.voxel_size},
                  {"near_distance", result.derived.near_distance},
                  {"min_points", result.derived.min_points},
                  {"max_gap", result.derived.max_gap},
                  {"min_length", result.derived.min_length}}}};
  j["points"] = {{"input", cloud.size()}, {"kept", result.kept_points}, {"voxels", result.voxels}};
  return j.dump(2) + "\n";
}

}  // namespace seamline::edges
