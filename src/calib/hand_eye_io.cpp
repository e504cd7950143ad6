#include "calib/hand_eye_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "calib/calibration_file.h"
#include "calib/pose_math.h"
#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline::calib {

namespace {

// Splits a CSV row into trimmed cells.
std::vector<std::string> cellsOf(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ls(line);
  for (std::string cell; std::getline(ls, cell, ',');) {
    const auto b = cell.find_first_not_of(" \t"), e = cell.find_last_not_of(" \t");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

bool isNumber(const std::string& cell) {
  char* end = nullptr;
  std::strtod(cell.c_str(), &end);
  return !cell.empty() && *end == '\0';
}

bool numbersOf(const std::vector<std::string>& cells, std::vector<double>& v) {
  v.clear();
  for (const auto& cell : cells) {
    char* end = nullptr;
    const double d = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0') return false;
    v.push_back(d);
  }
  return true;
}

// Rows of exactly `columns` finite numbers; `header` names them for messages.
// Each row is given to `row` with its location ("'f.csv' line 3").
template <class Row> void parseRows(const std::string& text, const std::string& name, std::size_t columns,
                                    const std::string& header, Row row) {
  std::istringstream in(text);
  std::string line;
  std::size_t lineNo = 0;
  bool seenData = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> cells = cellsOf(line);
    std::vector<double> v;
    const std::string where = "'" + name + "' line " + std::to_string(lineNo);
    if (!numbersOf(cells, v)) {
      // The header row: the first, with the columns' count and no number in it.
      if (!seenData && cells.size() == columns && std::none_of(cells.begin(), cells.end(), isNumber)) {
        seenData = true;
        continue;
      }
      throw Error(where + ": expected numbers " + header + ", got '" + line.substr(0, 120) + "'");
    }
    seenData = true;
    if (v.size() != columns)
      throw Error(where + ": expected " + std::to_string(columns) + " columns " + header + ", got " +
                  std::to_string(v.size()));
    for (double d : v)
      if (!std::isfinite(d)) throw Error(where + ": not a finite number");
    row(v, where);
  }
}

Eigen::Isometry3d poseOfRow(const std::vector<double>& v, std::size_t at, const std::string& where, const char* what) {
  const Eigen::Quaterniond q(v[at + 3], v[at + 4], v[at + 5], v[at + 6]);
  const double n = q.norm();
  if (std::abs(n - 1) > 1e-3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", n);
    throw Error(where + ": the " + what + "'s quaternion has length " + buf +
                "; a rotation is a unit quaternion w x y z (length 1 within 0.001)");
  }
  return poseFromQuaternion({v[at], v[at + 1], v[at + 2]}, q);
}

std::string fmt(double v) {
  if (std::isnan(v)) return ".nan";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

std::string fmt(const Eigen::Vector3d& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]"; }

void poseRow(std::ostringstream& out, const Eigen::Isometry3d& p) {
  Eigen::Quaterniond q(p.linear());
  if (q.w() < 0) q.coeffs() *= -1;
  const Eigen::Vector3d& t = p.translation();
  out << t.x() << "," << t.y() << "," << t.z() << "," << q.w() << "," << q.x() << "," << q.y() << "," << q.z();
}

const char* kPairsHeader = "fx,fy,fz,fqw,fqx,fqy,fqz,tx,ty,tz,tqw,tqx,tqy,tqz";
const char* kFlangeHeader = "fx,fy,fz,fqw,fqx,fqy,fqz";

}  // namespace

std::vector<PosePair> parsePosePairsCsv(const std::string& text, const std::string& name) {
  std::vector<PosePair> pairs;
  parseRows(text, name, 14, kPairsHeader, [&](const std::vector<double>& v, const std::string& where) {
    pairs.push_back({poseOfRow(v, 0, where, "flange"), poseOfRow(v, 7, where, "target")});
  });
  return pairs;
}

std::vector<PosePair> readPosePairsCsv(const std::string& path) { return parsePosePairsCsv(readTextFile(path), path); }

std::vector<Eigen::Isometry3d> parseFlangePosesCsv(const std::string& text, const std::string& name) {
  std::vector<Eigen::Isometry3d> poses;
  parseRows(text, name, 7, kFlangeHeader, [&](const std::vector<double>& v, const std::string& where) {
    poses.push_back(poseOfRow(v, 0, where, "flange"));
  });
  return poses;
}

std::vector<Eigen::Isometry3d> readFlangePosesCsv(const std::string& path) {
  return parseFlangePosesCsv(readTextFile(path), path);
}

std::string formatPosePairsCsv(const std::vector<PosePair>& pairs) {
  std::ostringstream out;
  out << kPairsHeader << "\n";
  out.setf(std::ios::fixed);
  out.precision(9);
  for (const auto& p : pairs) {
    poseRow(out, p.flange);
    out << ",";
    poseRow(out, p.target);
    out << "\n";
  }
  return out.str();
}

std::string formatFlangePosesCsv(const std::vector<Eigen::Isometry3d>& poses) {
  std::ostringstream out;
  out << kFlangeHeader << "\n";
  out.setf(std::ios::fixed);
  out.precision(9);
  for (const auto& p : poses) {
    poseRow(out, p);
    out << "\n";
  }
  return out.str();
}

std::string formatHandEyeYaml(const HandEyeResult& r) {
  const Eigen::Isometry3d& t = r.hand_eye;
  Eigen::Quaterniond q(t.linear());
  if (q.w() < 0) q.coeffs() *= -1;
  const Eigen::AngleAxisd aa(t.linear());
  const bool inHand = r.setup == HandEyeSetup::EyeInHand;
  std::ostringstream s;
  s << "# seamline calibration v1 (hand-eye, " << (inHand ? "eye-in-hand): flange" : "eye-to-hand): robot")
    << " = rotation * camera + translation (metres)\n";
  s << "kind: " << setupName(r.setup) << "\nmethod: " << methodName(r.method) << "\n";
  if (r.method == HandEyeMethod::Refined) s << "start: " << r.start << "  # the closed form it started from\n";
  s << "rotation:\n";
  for (int i = 0; i < 3; ++i) s << "  - " << fmt(Eigen::Vector3d(t.linear().row(i).transpose())) << "\n";
  s << "quaternion: [" << fmt(q.w()) << ", " << fmt(q.x()) << ", " << fmt(q.y()) << ", " << fmt(q.z())
    << "]  # w x y z\n";
  s << "axis_angle: {axis: " << fmt(aa.axis()) << ", angle_deg: " << fmt(aa.angle() * 180.0 / M_PI) << "}\n";
  s << "translation: " << fmt(t.translation()) << "\nscale: 1\n";
  s << "rms: " << fmt(r.rms_translation) << "  # m, the target's translation residuals\n";
  s << "rms_rotation_deg: " << fmt(r.rms_rotation_deg) << "\n";
  s << "target:  # " << (inHand ? "the target in the robot base" : "the target in the flange frame")
    << "\n  rotation:\n";
  for (int i = 0; i < 3; ++i) s << "    - " << fmt(Eigen::Vector3d(r.target.linear().row(i).transpose())) << "\n";
  s << "  translation: " << fmt(r.target.translation()) << "\n";
  s << "motions: {largest_rotation_deg: " << fmt(r.largest_rotation_deg)
    << ", second_axis_rotation_deg: " << fmt(r.second_axis_rotation_deg) << "}\n";
  s << "closed_forms:\n";
  for (const auto& c : r.closed_forms)
    s << "  - {method: " << c.method << ", rms_rotation_deg: " << fmt(c.failed ? NAN : c.rms_rotation_deg)
      << ", rms_translation: " << fmt(c.failed ? NAN : c.rms_translation)
      << ", failed: " << (c.failed ? "true" : "false") << "}\n";
  s << "pose_pairs:\n";
  if (r.poses.empty()) s << "  []\n";
  for (const auto& p : r.poses)
    s << "  - {rotation_deg: " << fmt(p.rotation_deg) << ", translation: " << fmt(p.translation)
      << ", leave_one_out_rotation_deg: " << fmt(p.leave_one_out_rotation_deg)
      << ", leave_one_out_translation: " << fmt(p.leave_one_out_translation)
      << ", suspicious: " << (p.suspicious ? "true" : "false") << "}\n";
  if (!r.warnings.empty()) {
    s << "warnings:\n";
    for (std::string w : r.warnings) {
      for (char& c : w)
        if (c == '"') c = '\'';
      s << "  - \"" << w << "\"\n";
    }
  }
  return s.str();
}

std::string handEyeJson(const HandEyeResult& r, const std::vector<PosePair>& pairs, const std::vector<BoardView>& views,
                        double total_ms) {
  using json = nlohmann::json;
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  auto maybe = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  auto quat = [](const Eigen::Matrix3d& R) {
    Eigen::Quaterniond q(R);
    if (q.w() < 0) q.coeffs() *= -1;
    return json{{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}};
  };
  auto pose = [&](const Eigen::Isometry3d& p) {
    json rows = json::array();
    for (int i = 0; i < 3; ++i) rows.push_back(vec(p.linear().row(i).transpose()));
    return json{{"rotation", rows}, {"translation", vec(p.translation())}, {"quaternion", quat(p.linear())}};
  };
  json j = pose(r.hand_eye);
  j["kind"] = setupName(r.setup);
  j["method"] = methodName(r.method);
  if (r.method == HandEyeMethod::Refined) j["start"] = r.start;
  j["scale"] = 1.0;
  j["rms"] = r.rms_translation;
  j["rms_rotation_deg"] = r.rms_rotation_deg;
  j["iterations"] = r.iterations;
  j["target"] = pose(r.target);
  j["motions"] = {{"largest_rotation_deg", r.largest_rotation_deg},
                  {"second_axis_rotation_deg", r.second_axis_rotation_deg}};
  j["closed_forms"] = json::array();
  for (const auto& c : r.closed_forms)
    j["closed_forms"].push_back({{"method", c.method},
                                 {"failed", c.failed},
                                 {"rms_rotation_deg", c.failed ? json(nullptr) : json(c.rms_rotation_deg)},
                                 {"rms_translation", c.failed ? json(nullptr) : json(c.rms_translation)}});
  j["pose_pairs"] = json::array();
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    const auto& p = r.poses[i];
    json e = {{"rotation_deg", p.rotation_deg},
              {"translation", p.translation},
              {"leave_one_out_rotation_deg", maybe(p.leave_one_out_rotation_deg)},
              {"leave_one_out_translation", maybe(p.leave_one_out_translation)},
              {"suspicious", p.suspicious}};
    if (i < pairs.size()) {
      e["flange"] = {{"translation", vec(pairs[i].flange.translation())},
                     {"quaternion", quat(pairs[i].flange.linear())}};
      e["target"] = {{"translation", vec(pairs[i].target.translation())},
                     {"quaternion", quat(pairs[i].target.linear())}};
    }
    j["pose_pairs"].push_back(e);
  }
  if (!views.empty()) {
    j["images"] = json::array();
    for (const auto& v : views)
      j["images"].push_back({{"image", v.image},
                             {"found", v.found},
                             {"reason", v.reason},
                             {"reprojection_px", v.found ? json(v.reprojection_px) : json(nullptr)}});
  }
  j["warnings"] = r.warnings;
  j["timings_ms"] = {{"total", total_ms}};
  return j.dump(2) + "\n";
}

std::string handEyeTable(const HandEyeResult& r) {
  std::ostringstream s;
  char buf[400];
  s << " pose | rotation deg | translation mm | leave-one-out deg | leave-one-out mm\n";
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    const auto& p = r.poses[i];
    std::snprintf(buf, sizeof buf, " %4zu | %12.4f | %14.3f | %17.4f | %16.3f%s\n", i + 1, p.rotation_deg,
                  p.translation * 1000, p.leave_one_out_rotation_deg, p.leave_one_out_translation * 1000,
                  p.suspicious ? "  <- check" : "");
    s << buf;
  }
  s << "residuals: the target's pose measured in the camera against the one the calibration predicts.\n";
  const bool inHand = r.setup == HandEyeSetup::EyeInHand;
  std::snprintf(buf, sizeof buf, "method %s", methodName(r.method));
  s << buf;
  if (r.method == HandEyeMethod::Refined) s << " (from " << r.start << ", " << r.iterations << " iterations)";
  std::snprintf(buf, sizeof buf, "; rms %.3f mm, %.4f deg\n", r.rms_translation * 1000, r.rms_rotation_deg);
  s << buf;
  Eigen::Quaterniond q(r.hand_eye.linear());
  if (q.w() < 0) q.coeffs() *= -1;
  const Eigen::AngleAxisd aa(r.hand_eye.linear());
  const Eigen::Vector3d& t = r.hand_eye.translation();
  std::snprintf(
      buf, sizeof buf,
      "the camera in the %s: rotation %.4f deg about (%.4f %.4f %.4f); quaternion w x y z %.6f %.6f %.6f %.6f; "
      "translation %.5f %.5f %.5f m\n",
      inHand ? "flange" : "robot base", aa.angle() * 180 / M_PI, aa.axis().x(), aa.axis().y(), aa.axis().z(), q.w(),
      q.x(), q.y(), q.z(), t.x(), t.y(), t.z());
  s << buf;
  s << "closed forms (rms mm, deg):";
  for (const auto& c : r.closed_forms) {
    if (c.failed)
      std::snprintf(buf, sizeof buf, " %s failed;", c.method.c_str());
    else
      std::snprintf(buf, sizeof buf, " %s %.3f, %.4f;", c.method.c_str(), c.rms_translation * 1000, c.rms_rotation_deg);
    s << buf;
  }
  std::snprintf(buf, sizeof buf,
                "\nmotions: the largest rotation between two poses %.1f deg, about a second axis %.1f deg\n",
                r.largest_rotation_deg, r.second_axis_rotation_deg);
  s << buf;
  for (const auto& w : r.warnings) s << "warning: " << w << "\n";
  return s.str();
}

HandEyeFile parseHandEyeText(const std::string& text, const std::string& name) {
  const CalibrationFile c = parseCalibrationTextAnyKind(text, name);
  if (c.kind.empty())
    throw Error("'" + name +
                "' is no hand-eye calibration (it has no kind: eye_in_hand); make one with "
                "seamline-cli handeye");
  if (c.transform.scale != 1.0) throw Error("hand-eye calibration '" + name + "': scale must be 1");
  HandEyeFile f;
  f.setup = c.kind == "eye_in_hand" ? HandEyeSetup::EyeInHand : HandEyeSetup::EyeToHand;
  f.hand_eye.linear() = c.transform.rotation;
  f.hand_eye.translation() = c.transform.translation;
  f.hand_eye = orthonormalised(f.hand_eye);
  return f;
}

HandEyeFile readHandEyeFile(const std::string& path) { return parseHandEyeText(readTextFile(path), path); }

}  // namespace seamline::calib
