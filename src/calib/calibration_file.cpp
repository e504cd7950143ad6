#include "calib/calibration_file.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline::calib {

namespace {

double number(const YAML::Node& n, const std::string& what, const std::string& name) {
  try {
    if (n.IsScalar()) {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    }
  } catch (const YAML::Exception&) {
  }
  throw Error("calibration '" + name + "': " + what + " must be a finite number");
}

Eigen::Vector3d vector3(const YAML::Node& n, const std::string& what, const std::string& name) {
  if (!n || !n.IsSequence() || n.size() != 3)
    throw Error("calibration '" + name + "': " + what + " must be a list of 3 numbers");
  return {number(n[0], what, name), number(n[1], what, name), number(n[2], what, name)};
}

std::string fmt(double v) {
  if (std::isnan(v)) return ".nan";  // YAML's spelling, e.g. a percentage of a zero coordinate
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

std::string fmt(const Eigen::Vector3d& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]"; }

}  // namespace

CalibrationFile parseCalibrationText(const std::string& text, const std::string& name) {
  CalibrationFile c = parseCalibrationTextAnyKind(text, name);
  if (c.kind == "eye_in_hand")
    throw Error("calibration '" + name +
                "' is an eye-in-hand calibration (the camera in the flange frame, from "
                "seamline-cli handeye): it does not map a capture into the robot base; use it with seamline-cli "
                "merge --hand-eye and the flange poses");
  return c;
}

CalibrationFile parseCalibrationTextAnyKind(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error("calibration '" + name + "' is not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw Error("calibration '" + name + "' must be a YAML map with rotation and translation");
  CalibrationFile c;
  if (root["kind"]) {
    const YAML::Node k = root["kind"];
    c.kind = k.IsScalar() ? k.Scalar() : "?";
    if (c.kind != "eye_in_hand" && c.kind != "eye_to_hand")
      throw Error("calibration '" + name + "': kind must be eye_in_hand or eye_to_hand (or absent), got '" +
                  c.kind.substr(0, 40) + "'");
  }
  if (root["rotation"]) {
    const YAML::Node r = root["rotation"];
    if (!r.IsSequence() || r.size() != 3)
      throw Error("calibration '" + name + "': rotation must be 3 rows of 3 numbers");
    for (int i = 0; i < 3; ++i) c.transform.rotation.row(i) = vector3(r[i], "rotation row", name).transpose();
  } else if (root["quaternion"]) {
    const YAML::Node q = root["quaternion"];
    if (!q.IsSequence() || q.size() != 4) throw Error("calibration '" + name + "': quaternion must be [w, x, y, z]");
    Eigen::Quaterniond quat(number(q[0], "quaternion", name), number(q[1], "quaternion", name),
                            number(q[2], "quaternion", name), number(q[3], "quaternion", name));
    if (quat.norm() < 1e-9) throw Error("calibration '" + name + "': quaternion is zero");
    c.transform.rotation = quat.normalized().toRotationMatrix();
  } else {
    throw Error("calibration '" + name + "' has no rotation (3x3) or quaternion");
  }
  const Eigen::Matrix3d& R = c.transform.rotation;
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || std::abs(R.determinant() - 1) > 1e-3)
    throw Error("calibration '" + name + "': rotation is not a rotation matrix (orthonormal, determinant 1)");
  if (!root["translation"]) throw Error("calibration '" + name + "' has no translation");
  c.transform.translation = vector3(root["translation"], "translation", name);
  if (root["scale"]) c.transform.scale = number(root["scale"], "scale", name);
  if (!(c.transform.scale > 0)) throw Error("calibration '" + name + "': scale must be greater than 0");
  if (root["rms"]) c.rms = number(root["rms"], "rms", name);
  if (root["span"]) c.span = number(root["span"], "span", name);
  if (root["pairs"] && root["pairs"].IsSequence()) {
    for (const auto& p : root["pairs"]) {
      PairResidual r;
      r.sensor = vector3(p["sensor"], "pairs.sensor", name);
      r.robot = vector3(p["robot"], "pairs.robot", name);
      if (p["transformed"]) r.transformed = vector3(p["transformed"], "pairs.transformed", name);
      if (p["error"]) r.error = number(p["error"], "pairs.error", name);
      if (p["percent_error"] && p["percent_error"].IsSequence() && p["percent_error"].size() == 3)
        for (int k = 0; k < 3; ++k) r.percent_error[k] = p["percent_error"][k].as<double>(std::nan(""));
      if (p["percent_of_span"]) r.percent_of_span = number(p["percent_of_span"], "pairs.percent_of_span", name);
      if (p["leave_one_out_error"])
        r.leave_one_out_error = number(p["leave_one_out_error"], "pairs.leave_one_out_error", name);
      if (p["weight"]) r.weight = number(p["weight"], "pairs.weight", name);
      if (!(r.weight >= 0)) throw Error("calibration '" + name + "': a pair's weight must not be negative");
      c.pairs.push_back(r);
    }
  }
  return c;
}

CalibrationFile readCalibrationFile(const std::string& path) { return parseCalibrationText(readTextFile(path), path); }

std::string formatCalibrationYaml(const CalibrationFile& c) {
  const SimilarityTransform& t = c.transform;
  const Eigen::Quaterniond q(t.rotation);
  const Eigen::AngleAxisd aa(t.rotation);
  const SimilarityTransform inv = t.inverse();
  std::ostringstream s;
  s << "# seamline calibration v1: robot = scale * rotation * sensor + translation (metres)\n";
  s << "rotation:\n";
  for (int i = 0; i < 3; ++i) s << "  - " << fmt(Eigen::Vector3d(t.rotation.row(i).transpose())) << "\n";
  s << "quaternion: [" << fmt(q.w()) << ", " << fmt(q.x()) << ", " << fmt(q.y()) << ", " << fmt(q.z())
    << "]  # w x y z\n";
  s << "axis_angle: {axis: " << fmt(aa.axis()) << ", angle_deg: " << fmt(aa.angle() * 180.0 / M_PI) << "}\n";
  s << "translation: " << fmt(t.translation) << "\n";
  s << "scale: " << fmt(t.scale) << "\n";
  s << "rms: " << fmt(c.rms) << "\n";
  s << "span: " << fmt(c.span) << "  # m, the largest distance between two robot control points\n";
  s << "inverse:  # sensor = scale * rotation * robot + translation\n  rotation:\n";
  for (int i = 0; i < 3; ++i) s << "    - " << fmt(Eigen::Vector3d(inv.rotation.row(i).transpose())) << "\n";
  s << "  translation: " << fmt(inv.translation) << "\n  scale: " << fmt(inv.scale) << "\n";
  s << "pairs:\n";
  if (c.pairs.empty()) s << "  []\n";
  for (const auto& p : c.pairs) {
    s << "  - {sensor: " << fmt(p.sensor) << ", robot: " << fmt(p.robot) << ", transformed: " << fmt(p.transformed)
      << ", error: " << fmt(p.error) << ", percent_error: " << fmt(p.percent_error)
      << ", percent_of_span: " << fmt(p.percent_of_span) << ", leave_one_out_error: " << fmt(p.leave_one_out_error);
    if (p.weight != 1.0) s << ", weight: " << fmt(p.weight);
    s << "}\n";
  }
  if (!c.warnings.empty()) {
    s << "warnings:\n";
    for (std::string w : c.warnings) {
      std::replace(w.begin(), w.end(), '"', '\'');
      s << "  - \"" << w << "\"\n";
    }
  }
  return s.str();
}

void writeCalibrationFile(const CalibrationFile& c, const std::string& path) {
  const std::string text = formatCalibrationYaml(c);
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

}  // namespace seamline::calib
