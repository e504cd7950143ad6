#include "calib/horn.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline::calib {

namespace {

struct Spread {
  Eigen::Vector3d sqrt_eigen = Eigen::Vector3d::Zero();  // standard deviations, descending
};

Spread spreadOf(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  cov /= double(pts.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Spread s;
  for (int i = 0; i < 3; ++i) s.sqrt_eigen[i] = std::sqrt(std::max(0.0, es.eigenvalues()(2 - i)));
  return s;
}

void checkLayout(const std::vector<Eigen::Vector3d>& pts, const char* which) {
  const Spread s = spreadOf(pts);
  if (s.sqrt_eigen[0] < 1e-9)
    throw Error(std::string("calibration needs at least 3 control points that are not collinear; the ") + which +
                " points all coincide");
  if (s.sqrt_eigen[1] < 1e-7 * s.sqrt_eigen[0] + 1e-12)
    throw Error(std::string("calibration needs at least 3 control points that are not collinear; the ") + which +
                " points lie on one line");
}

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f mm", metres * 1000);
  return buf;
}

// Leave-one-out over the pairs the fit uses (`used`): each predicted from the
// others (needs 3 others), and flagged when it stands far above their median.
// A left-out pair is predicted by the fit itself, which never saw it.
void addLeaveOneOut(const std::vector<PointPair>& pairs, const std::vector<std::size_t>& used,
                    const CalibrationOptions& options, CalibrationFile& c) {
  for (auto& r : c.pairs)
    if (!r.used()) r.leave_one_out_error = r.error;
  if (used.size() < 4) {
    c.warnings.push_back("with " + std::to_string(used.size()) +
                         " pairs the fit has no redundancy: a mis-measured point cannot be detected; use 5 or more");
    return;
  }
  std::vector<double> loo;
  for (std::size_t i : used) {
    std::vector<PointPair> rest;
    for (std::size_t j : used)
      if (j != i) rest.push_back(pairs[j]);
    try {
      const SimilarityTransform t = solveHorn(rest, options.estimate_scale);
      c.pairs[i].leave_one_out_error = (t.apply(pairs[i].sensor) - pairs[i].robot).norm();
    } catch (const Error&) {
      c.pairs[i].leave_one_out_error = std::numeric_limits<double>::quiet_NaN();
    }
    loo.push_back(c.pairs[i].leave_one_out_error);
  }
  for (std::size_t k = 0; k < used.size(); ++k) {
    std::vector<double> others;
    for (std::size_t j = 0; j < loo.size(); ++j)
      if (j != k && std::isfinite(loo[j])) others.push_back(loo[j]);
    if (others.empty() || !std::isfinite(loo[k])) continue;
    std::nth_element(others.begin(), others.begin() + others.size() / 2, others.end());
    const double median = others[others.size() / 2];
    if (loo[k] > options.suspicious_factor * median && loo[k] > options.suspicious_min_error) {
      c.pairs[used[k]].suspicious = true;
      c.warnings.push_back("pair " + std::to_string(used[k] + 1) + " is off by " + mm(loo[k]) +
                           " when predicted from the others (their median: " + mm(median) +
                           "): re-measure it or leave it out (weight 0)");
    }
  }
}

}  // namespace

SimilarityTransform solveHorn(const std::vector<PointPair>& pairs, bool estimate_scale) {
  if (pairs.size() < 3)
    throw Error("calibration needs at least 3 control points that are not collinear; got " +
                std::to_string(pairs.size()));
  double wsum = 0;
  Eigen::Vector3d cs = Eigen::Vector3d::Zero(), cr = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> sensorPts, robotPts;
  for (const auto& p : pairs) {
    if (!p.sensor.allFinite() || !p.robot.allFinite() || !std::isfinite(p.weight))
      throw Error("calibration pairs must be finite numbers");
    if (p.weight < 0) throw Error("calibration weights must not be negative");
    wsum += p.weight;
    cs += p.weight * p.sensor;
    cr += p.weight * p.robot;
    if (p.weight > 0) {
      sensorPts.push_back(p.sensor);
      robotPts.push_back(p.robot);
    }
  }
  if (sensorPts.size() < 3)
    throw Error("calibration needs at least 3 control points with a weight above 0; got " +
                std::to_string(sensorPts.size()));
  checkLayout(sensorPts, "sensor");
  checkLayout(robotPts, "robot");
  cs /= wsum;
  cr /= wsum;

  // Horn's M = sum w (sensor - cs)(robot - cr)^T and his symmetric 4x4 matrix N.
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  double ss = 0;
  for (const auto& p : pairs) {
    const Eigen::Vector3d a = p.sensor - cs, b = p.robot - cr;
    M += p.weight * a * b.transpose();
    ss += p.weight * a.squaredNorm();
  }
  const double Sxx = M(0, 0), Sxy = M(0, 1), Sxz = M(0, 2), Syx = M(1, 0), Syy = M(1, 1), Syz = M(1, 2), Szx = M(2, 0),
               Szy = M(2, 1), Szz = M(2, 2);
  Eigen::Matrix4d N;
  N << Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx, Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz, Szx - Sxz,
      Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy, Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(N);
  if (es.info() != Eigen::Success) throw Error("calibration failed: the eigen decomposition did not converge");
  // The eigenvector of the largest eigenvalue is the rotation as (w, x, y, z).
  const Eigen::Vector4d q = es.eigenvectors().col(3);
  Eigen::Quaterniond quat(q(0), q(1), q(2), q(3));
  quat.normalize();
  if (quat.w() < 0) quat.coeffs() *= -1;  // one of the two equal signs, by convention w >= 0

  SimilarityTransform t;
  t.rotation = quat.toRotationMatrix();
  if (estimate_scale) {
    // The least-squares scale for robot = s R sensor + T (as Umeyama's).
    double num = 0;
    for (const auto& p : pairs) num += p.weight * (p.robot - cr).dot(t.rotation * (p.sensor - cs));
    t.scale = num / ss;
    if (!(t.scale > 0))
      throw Error("calibration failed: the estimated scale is not positive (are the pairs mirrored?)");
  }
  t.translation = cr - t.scale * (t.rotation * cs);
  return t;
}

CalibrationFile calibrate(const std::vector<PointPair>& pairs, const CalibrationOptions& options) {
  CalibrationFile c;
  c.transform = solveHorn(pairs, options.estimate_scale);
  // A pair with weight 0 is one the operator left out: it is listed with its
  // residual, but rms, span, leave-one-out flags and warnings are about the rest.
  double sum2 = 0, wsum = 0;
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PointPair& p = pairs[i];
    PairResidual r;
    r.sensor = p.sensor;
    r.robot = p.robot;
    r.weight = p.weight;
    r.transformed = c.transform.apply(p.sensor);
    r.error = (r.transformed - p.robot).norm();
    for (int k = 0; k < 3; ++k)
      r.percent_error[k] = std::abs(p.robot[k]) > 1e-12 ? std::abs((r.transformed[k] - p.robot[k]) / p.robot[k]) * 100
                                                        : std::numeric_limits<double>::quiet_NaN();
    sum2 += p.weight * r.error * r.error;
    wsum += p.weight;
    if (r.used()) used.push_back(i);
    c.pairs.push_back(r);
  }
  c.rms = std::sqrt(sum2 / wsum);  // solveHorn refused a total weight of 0
  for (std::size_t a : used)
    for (std::size_t b : used) c.span = std::max(c.span, (pairs[a].robot - pairs[b].robot).norm());
  for (auto& r : c.pairs) r.percent_of_span = c.span > 0 ? r.error / c.span * 100 : 0;
  addLeaveOneOut(pairs, used, options, c);

  // Nearly degenerate layouts, of the points the fit uses.
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i : used) pts.push_back(pairs[i].sensor);
  const Spread s = spreadOf(pts);
  if (s.sqrt_eigen[1] < 0.05 * s.sqrt_eigen[0])
    c.warnings.push_back("the points are almost collinear (" + mm(s.sqrt_eigen[1]) + " across a line of spread " +
                         mm(s.sqrt_eigen[0]) + "): the rotation about that line is poorly determined");
  if (s.sqrt_eigen[0] < 0.05)
    c.warnings.push_back("all points lie within a small volume (spread " + mm(s.sqrt_eigen[0]) +
                         "): errors grow quickly away from them; spread them through the working volume");
  else if (s.sqrt_eigen[2] < 0.02 * s.sqrt_eigen[0])
    c.warnings.push_back("all points lie nearly in one plane (" + mm(s.sqrt_eigen[2]) +
                         " out of it): add points at other heights");
  return c;
}

std::vector<PointPair> parsePairsCsv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  std::vector<PointPair> pairs;
  std::size_t lineNo = 0;
  bool seenData = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      const auto b = cell.find_first_not_of(" \t"), e = cell.find_last_not_of(" \t");
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    std::vector<double> v;
    bool numeric = true;
    for (const auto& cell : cells) {
      char* end = nullptr;
      const double d = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') {
        numeric = false;
        break;
      }
      v.push_back(d);
    }
    const std::string where = "'" + name + "' line " + std::to_string(lineNo);
    if (!numeric) {
      if (!seenData && pairs.empty() && cells.size() >= 6) {  // the header row
        seenData = true;
        continue;
      }
      throw Error(where + ": expected numbers xs,ys,zs,xr,yr,zr[,weight], got '" + line + "'");
    }
    seenData = true;
    if (v.size() != 6 && v.size() != 7)
      throw Error(where + ": expected 6 columns xs,ys,zs,xr,yr,zr (and an optional weight), got " +
                  std::to_string(v.size()));
    for (double d : v)
      if (!std::isfinite(d)) throw Error(where + ": not a finite number");
    PointPair p;
    p.sensor = {v[0], v[1], v[2]};
    p.robot = {v[3], v[4], v[5]};
    if (v.size() == 7) p.weight = v[6];
    if (p.weight < 0) throw Error(where + ": a weight must not be negative");
    pairs.push_back(p);
  }
  return pairs;
}

std::vector<PointPair> readPairsCsv(const std::string& path) { return parsePairsCsv(readTextFile(path), path); }

std::string formatPairsCsv(const std::vector<PointPair>& pairs) {
  const bool weights = std::any_of(pairs.begin(), pairs.end(), [](const PointPair& p) { return p.weight != 1.0; });
  std::ostringstream out;
  out << "xs,ys,zs,xr,yr,zr" << (weights ? ",weight" : "") << "\n";
  out.setf(std::ios::fixed);
  out.precision(9);
  for (const auto& p : pairs) {
    out << p.sensor.x() << "," << p.sensor.y() << "," << p.sensor.z() << "," << p.robot.x() << "," << p.robot.y() << ","
        << p.robot.z();
    if (weights) out << "," << p.weight;
    out << "\n";
  }
  return out.str();
}

void writePairsCsv(const std::vector<PointPair>& pairs, const std::string& path) {
  const std::string text = formatPairsCsv(pairs);
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

std::string calibrationJson(const CalibrationFile& c) {
  using json = nlohmann::json;
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  auto maybe = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  const auto& t = c.transform;
  const Eigen::Quaterniond q(t.rotation);
  json j;
  j["rotation"] = json::array();
  for (int i = 0; i < 3; ++i) j["rotation"].push_back(vec(t.rotation.row(i).transpose()));
  j["translation"] = vec(t.translation);
  j["scale"] = t.scale;
  j["quaternion"] = {{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}};
  j["rms"] = c.rms;
  j["pairs"] = json::array();
  for (const auto& p : c.pairs)
    j["pairs"].push_back({{"sensor", vec(p.sensor)},
                          {"robot", vec(p.robot)},
                          {"transformed", vec(p.transformed)},
                          {"error", p.error},
                          {"percent_error", json::array({maybe(p.percent_error.x()), maybe(p.percent_error.y()),
                                                         maybe(p.percent_error.z())})},
                          {"percent_of_span", p.percent_of_span},
                          {"weight", p.weight}});
  return j.dump(2) + "\n";
}

std::string residualTable(const CalibrationFile& c) {
  std::ostringstream s;
  char buf[400];
  s << " pair |        sensor C_k (m)        |         robot C_r (m)        |     transformed C_t (m)      | error mm |"
       " % of span |   % error x       y       z | leave-one-out mm\n";
  // The paper's per-axis figure divides by the robot coordinate: near 0 it is
  // large for any error. Such entries get a star and a note.
  const double nearZero = 0.05 * c.span;
  bool starred = false;
  for (std::size_t i = 0; i < c.pairs.size(); ++i) {
    const auto& p = c.pairs[i];
    auto pct = [&](int k) {
      char b[16];
      const double v = p.percent_error[k];
      const bool star = std::abs(p.robot[k]) < nearZero;
      starred = starred || star;
      if (std::isfinite(v))
        std::snprintf(b, sizeof b, "%7.3f%s", v, star ? "*" : " ");
      else
        std::snprintf(b, sizeof b, "%7s%s", "-", star ? "*" : " ");
      return std::string(b);
    };
    std::snprintf(
        buf, sizeof buf,
        " %4zu | %8.4f %8.4f %8.4f | %8.4f %8.4f %8.4f | %8.4f %8.4f %8.4f | %8.3f | %9.4f | %s%s%s | %8.3f%s\n", i + 1,
        p.sensor.x(), p.sensor.y(), p.sensor.z(), p.robot.x(), p.robot.y(), p.robot.z(), p.transformed.x(),
        p.transformed.y(), p.transformed.z(), p.error * 1000, p.percent_of_span, pct(0).c_str(), pct(1).c_str(),
        pct(2).c_str(), p.leave_one_out_error * 1000,
        p.suspicious ? "  <- check"
        : p.used()   ? ""
                     : "  (weight 0: left out)");
    s << buf;
  }
  std::snprintf(buf, sizeof buf,
                "%% of span: the error as a percentage of the %.1f mm between the two farthest robot points.\n",
                c.span * 1000);
  s << buf;
  if (starred)
    s << "*: the robot coordinate is within 5 % of the span of 0, so the per-axis percentage (the paper's "
         "|(C_t - C_r) / C_r|) is large for a small error; read % of span instead.\n";
  const Eigen::Quaterniond q(c.transform.rotation);
  const Eigen::AngleAxisd aa(c.transform.rotation);
  std::snprintf(buf, sizeof buf,
                "rms %.3f mm; scale %.6f; rotation %.4f deg about (%.4f %.4f %.4f); quaternion w x y z %.6f %.6f %.6f "
                "%.6f; translation %.4f %.4f %.4f m\n",
                c.rms * 1000, c.transform.scale, aa.angle() * 180 / M_PI, aa.axis().x(), aa.axis().y(), aa.axis().z(),
                q.w(), q.x(), q.y(), q.z(), c.transform.translation.x(), c.transform.translation.y(),
                c.transform.translation.z());
  s << buf;
  for (const auto& w : c.warnings) s << "warning: " << w << "\n";
  return s.str();
}

}  // namespace seamline::calib
