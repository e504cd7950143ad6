#include "seam/path_file.h"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/text_rows.h"

namespace seamline::seam {

namespace {
OrientedPoint mapped(const OrientedPoint& p, const SimilarityTransform* robot) {
  if (!robot) return p;
  OrientedPoint q;
  q.position = robot->apply(p.position);
  q.tangent = robot->applyToDirection(p.tangent);
  q.normal = robot->applyToDirection(p.normal);
  return q;
}
}  // namespace

std::string formatPathFile(const std::vector<OrientedPoint>& path, const SimilarityTransform* robot) {
  std::ostringstream s;
  s << "# seamline path v1\n# frame: " << (robot ? "robot" : "sensor") << "\n# columns: x y z tx ty tz nx ny nz\n";
  char buf[256];
  for (const auto& p0 : path) {
    const OrientedPoint p = mapped(p0, robot);
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", p.position.x(), p.position.y(),
                  p.position.z(), p.tangent.x(), p.tangent.y(), p.tangent.z(), p.normal.x(), p.normal.y(),
                  p.normal.z());
    s << buf;
  }
  return s.str();
}

void writePathFile(const std::vector<OrientedPoint>& path, const SimilarityTransform* robot, const std::string& file) {
  const std::string text = formatPathFile(path, robot);
  writeFileAtomically(file, [&](std::ostream& o) { o << text; });
}

PathFile parsePathFile(const std::string& text, const std::string& name) {
  const TextRows rows = parseTextRows(text, name, TextFormat{"# seamline path v1", "path"});
  PathFile out;
  out.frame = rows.frame;
  for (const TextRow& r : rows.rows) {
    const auto& v = r.values;
    if (v.size() < 9)
      throw Error("'" + name + "' line " + std::to_string(r.line) +
                  ": a path row needs 9 numbers (x y z tx ty tz nx ny nz), got " + std::to_string(v.size()));
    OrientedPoint p;
    p.position = {v[0], v[1], v[2]};
    p.tangent = {v[3], v[4], v[5]};
    p.normal = {v[6], v[7], v[8]};
    out.points.push_back(p);
  }
  return out;
}

std::vector<OrientedPoint> readPathFile(const std::string& file) {
  return parsePathFile(readTextFile(file), file).points;
}

std::string seamReportJson(const SeamResult& r, const SimilarityTransform* robot,
                           const std::vector<std::pair<std::string, double>>& extra_timings) {
  using json = nlohmann::json;
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json j;
  j["frame"] = robot ? "robot" : "sensor";
  j["counts"] = json::object();
  for (const auto& [name, n] : r.counts) j["counts"][name] = n;
  j["spline"] = {{"degree", 3},
                 {"knot_spacing", r.spline.knot_step},
                 {"knots", r.spline.control.size() > 3 ? r.spline.control.size() - 3 + 1 : 0},
                 {"smoothing", r.spline.smoothing},
                 {"smoothing_chosen_by", r.spline.chosen_by_gcv ? "generalised cross-validation" : "config"},
                 {"length", pathLength(r.path)},  // the path delivered, as the workbench gives it
                 {"marker_width", r.marker_width},
                 {"closed", r.closed}};
  j["residual_rms"] = r.spline.residual_rms;
  j["points"] = json::array();
  for (const auto& p0 : r.path) {
    const OrientedPoint p = mapped(p0, robot);
    j["points"].push_back({{"position", vec(p.position)}, {"tangent", vec(p.tangent)}, {"normal", vec(p.normal)}});
  }
  json timings = json::object();
  for (const auto& [name, ms] : extra_timings) timings[name] = ms;
  for (const auto& [name, ms] : r.timings_ms) timings[name] = ms;
  timings["total"] = r.total_ms;
  j["timings_ms"] = timings;
  return j.dump(2) + "\n";
}

}  // namespace seamline::seam
