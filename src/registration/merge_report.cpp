#include "registration/merge_report.h"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace seamline::registration {

std::string mergeJson(const MergeResult& r, const std::vector<std::string>& names,
                      const std::vector<Eigen::Isometry3d>& flange, bool refined,
                      const std::vector<std::pair<std::string, double>>& timings_ms) {
  using json = nlohmann::json;
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  auto pose = [&](const Eigen::Isometry3d& p) {
    Eigen::Quaterniond q(p.linear());
    if (q.w() < 0) q.coeffs() *= -1;
    return json{{"translation", vec(p.translation())},
                {"quaternion", {{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}}};
  };
  json j;
  j["frame"] = "robot";
  j["refine"] = refined;
  j["points"] = r.cloud.size();
  j["views"] = json::array();
  for (std::size_t k = 0; k < r.views.size(); ++k) {
    const ViewReport& v = r.views[k];
    json e = {{"cloud", k < names.size() ? names[k] : ""},
              {"points", v.points},
              {"begin", r.cloud.views.empty() ? 0u : r.cloud.views[k].begin},
              {"sensor", pose(v.sensor_pose)},
              {"sensor_position", vec(v.sensor_pose.translation())}};
    if (k < flange.size()) e["flange"] = pose(flange[k]);
    if (refined)
      e["refinement"] = {{"refined", v.refined},
                         {"correction", pose(v.correction)},
                         {"translation", v.correction_translation},
                         {"rotation_deg", v.correction_rotation_deg},
                         {"overlap_samples", v.overlap},
                         {"overlap_rms_before", v.overlap_rms_before},
                         {"overlap_rms_after", v.overlap_rms_after},
                         {"constrained_directions", v.constrained}};
    j["views"].push_back(e);
  }
  if (refined) {
    j["voxel_size"] = r.voxel_size;
    j["overlap_rms_before"] = r.overlap_rms_before;
    j["overlap_rms_after"] = r.overlap_rms_after;
  }
  j["warnings"] = r.warnings;
  j["timings_ms"] = json::object();
  for (const auto& [stage, ms] : timings_ms) j["timings_ms"][stage] = ms;
  return j.dump(2) + "\n";
}

std::string mergeTable(const MergeResult& r, const std::vector<std::string>& names, bool refined) {
  std::ostringstream s;
  char buf[512];
  s << " view |   points | sensor position in the base (m)  "
    << (refined ? "| correction mm    deg | overlap samples | overlap rms mm before -> after" : "") << "\n";
  for (std::size_t k = 0; k < r.views.size(); ++k) {
    const ViewReport& v = r.views[k];
    const Eigen::Vector3d& o = v.sensor_pose.translation();
    std::snprintf(buf, sizeof buf, " %4zu | %8zu | %9.4f %9.4f %9.4f ", k + 1, v.points, o.x(), o.y(), o.z());
    s << buf;
    if (refined) {
      if (k == 0)
        std::snprintf(buf, sizeof buf, "| the reference        | %15zu | %6.3f -> %6.3f", v.overlap,
                      v.overlap_rms_before * 1000, v.overlap_rms_after * 1000);
      else
        std::snprintf(buf, sizeof buf, "| %12.3f %7.4f | %15zu | %6.3f -> %6.3f%s", v.correction_translation * 1000,
                      v.correction_rotation_deg, v.overlap, v.overlap_rms_before * 1000, v.overlap_rms_after * 1000,
                      v.refined ? "" : "  (not moved)");
      s << buf;
    }
    s << "   " << (k < names.size() ? names[k] : "") << "\n";
  }
  if (refined) {
    std::snprintf(buf, sizeof buf,
                  "correction: how far ICP moved the view's centroid and turned it; overlap rms: point-to-plane "
                  "distances to the other views (voxel %.1f mm); all views %.3f -> %.3f mm\n",
                  r.voxel_size * 1000, r.overlap_rms_before * 1000, r.overlap_rms_after * 1000);
    s << buf;
  }
  for (const auto& w : r.warnings) s << "warning: " << w << "\n";
  return s.str();
}

}  // namespace seamline::registration
