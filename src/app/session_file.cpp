#include "app/session_file.h"
#include "app/seam_paths.h"
#include "app/weld_settings_json.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "calib/calibration_file.h"
#include "calib/horn.h"
#include "core/atomic_file.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "core/number_cast.h"

namespace seamline::app {

namespace {

using json = nlohmann::json;
constexpr int kVersion = 1;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// JSON has no infinity: the config's open limits are written as "inf" / "-inf".
json number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double toNumber(const json& j, const std::string& what) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string() && j.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  if (j.is_string() && j.get<std::string>() == "-inf") return -std::numeric_limits<double>::infinity();
  throw Error(what + " must be a number");
}

// A whole number of type T. Not json::get<T>: on a floating value (1e300) it is
// a plain cast, undefined beyond T's range, and on a large integer it wraps.
// A whole floating value (3.0) is accepted, as get<T> did.
template <class T> T toWhole(const json& j, const std::string& what) {
  std::optional<T> v;
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())) v = static_cast<T>(u);
  } else if (j.is_number_integer()) {
    const auto i = j.get<std::int64_t>();
    if (i >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
        i <= static_cast<std::int64_t>(std::numeric_limits<T>::max()))
      v = static_cast<T>(i);
  } else if (j.is_number_float()) {
    v = wholeOf<T>(j.get<double>());
  } else {
    throw Error(what + " must be a whole number");
  }
  if (!v)
    throw Error(what + " must be a whole number from " + std::to_string(std::numeric_limits<T>::min()) + " to " +
                std::to_string(std::numeric_limits<T>::max()) + ", got " + j.dump());
  return *v;
}

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }
std::string field(const std::string& object, const char* key) { return object.empty() ? key : object + "." + key; }

Eigen::Vector3d toVec(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw Error(what + " must be a list of three numbers");
  return {toNumber(j[0], item(what, 0)), toNumber(j[1], item(what, 1)), toNumber(j[2], item(what, 2))};
}

// nlohmann's "[json.exception.type_error.302] type must be string, but is number"
// as a person reads it: "expected a string, got a number".
std::string plainJsonError(const json::exception& e) {
  std::string m = e.what();
  const auto close = m.find("] ");
  if (m.rfind("[json.exception.", 0) == 0 && close != std::string::npos) m = m.substr(close + 2);
  const auto rephrase = [&](const std::string& head, const std::string& mid, const std::string& to,
                            const std::string& to_mid) {
    if (m.rfind(head, 0) != 0) return false;
    const auto at = m.find(mid, head.size());
    if (mid.empty() || at == std::string::npos) return false;
    m = to + m.substr(head.size(), at - head.size()) + to_mid + m.substr(at + mid.size());
    return true;
  };
  if (rephrase("type must be ", ", but is ", "expected a ", ", got a ")) {
    for (const char* word : {"array", "object"})
      for (auto at = m.find(std::string("a ") + word); at != std::string::npos; at = m.find(std::string("a ") + word))
        m.replace(at, 1, "an");
    return m;
  }
  if (m.rfind("cannot use at() with ", 0) == 0) return "expected an object with named fields, got a " + m.substr(21);
  if (m.rfind("cannot use operator[] with ", 0) == 0) return "expected an object, got a " + m.substr(27);
  if (rephrase("key '", "' not found", "the field '", "' is missing")) return m;
  return m;
}

// A field of the wrong type or shape, named by its path in the file
// ("lines[2].kept: expected a boolean, got a string").
class FieldError : public Error {
 public:
  using Error::Error;
};

// `read`, with nlohmann's errors said of the field at `where`.
template <class F> auto reading(const std::string& where, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const json::exception& e) {
    throw FieldError(where.empty() ? plainJsonError(e) : where + ": " + plainJsonError(e));
  }
}

std::string aType(const json& j) {
  const std::string t = j.type_name();
  return (t == "array" || t == "object" ? "an " : "a ") + t;
}

// The field `key` of the object at `where`: an error when it is missing or that is no object.
const json& required(const json& object, const std::string& where, const char* key) {
  return reading(where, [&]() -> const json& { return object.at(key); });
}

// The field `key` as a T, or `fallback` when it is absent.
template <class T> T optional(const json& object, const std::string& where, const char* key, const T& fallback) {
  return reading(field(where, key), [&] { return object.value(key, fallback); });
}

template <class T> T as(const json& j, const std::string& where) {
  return reading(where, [&] { return j.get<T>(); });
}

// A list (of `size` values, when given).
const json& listAt(const json& j, const std::string& where, std::size_t size = 0) {
  if (!j.is_array()) throw FieldError(where + ": expected an array, got " + aType(j));
  if (size && j.size() != size)
    throw FieldError(where + ": expected " + std::to_string(size) + " values, got " + std::to_string(j.size()));
  return j;
}

json paramToJson(const ParamValue& v) {
  struct Visitor {
    json operator()(bool b) const { return b; }
    json operator()(long long i) const { return i; }
    json operator()(double d) const { return number(d); }
    json operator()(const Range& r) const { return json::array({number(r.min), number(r.max)}); }
    json operator()(const IntRange& r) const { return json::array({r.min, r.max}); }
    json operator()(const Eigen::Vector3d& p) const { return vec(p); }
    json operator()(const std::string& s) const { return s; }
  };
  return std::visit(Visitor{}, v);
}

ParamValue paramFromJson(const ParamInfo& p, const json& j) {
  const std::string what = "config key '" + p.key + "'";
  switch (p.kind) {
    case ParamKind::Bool:
      if (!j.is_boolean()) throw Error(what + " must be true or false");
      return j.get<bool>();
    case ParamKind::Int:
      if (!j.is_number_integer()) throw Error(what + " must be a whole number");
      return toWhole<long long>(j, what);
    case ParamKind::Real: return toNumber(j, what);
    case ParamKind::Range:
      if (!j.is_array() || j.size() != 2) throw Error(what + " must be [min, max]");
      return Range{toNumber(j[0], what), toNumber(j[1], what)};
    case ParamKind::IntRange:
      if (!j.is_array() || j.size() != 2 || !j[0].is_number_integer() || !j[1].is_number_integer())
        throw Error(what + " must be [min, max] of whole numbers");
      return IntRange{toWhole<int>(j[0], what), toWhole<int>(j[1], what)};
    case ParamKind::Vector3: return toVec(j, what);
    case ParamKind::Choice:
      if (!j.is_string()) throw Error(what + " must be a word");
      return j.get<std::string>();
  }
  return {};
}

json lineToJson(const edit::EditableLine& l) {
  json j = {{"id", l.uid},
            {"p0", vec(l.p0)},
            {"p1", vec(l.p1)},
            {"planes", json::array({l.planes[0], l.planes[1]})},
            {"normals", json::array({vec(l.normals[0]), vec(l.normals[1])})},
            {"angle_deg", l.angle_deg},
            {"concave", l.concave},
            {"length", l.length()},
            {"kept", l.kept},
            {"source", l.source == edit::LineSource::Detected ? "detected" : "hand"},
            {"name", l.name},
            {"edited", l.edited},
            {"detected_p0", vec(l.detected_p0)},
            {"detected_p1", vec(l.detected_p1)}};
  if (l.origin >= 0) j["origin"] = l.origin;
  return j;
}

// `where`: the line's place in the file ("lines[2]"), for the messages.
edit::EditableLine lineFromJson(const json& l, const std::string& where) {
  edit::EditableLine e;
  e.uid = toWhole<int>(required(l, where, "id"), field(where, "id"));
  e.p0 = toVec(required(l, where, "p0"), field(where, "p0"));
  e.p1 = toVec(required(l, where, "p1"), field(where, "p1"));
  if (l.contains("planes")) {
    const std::string w = field(where, "planes");
    const json& planes = listAt(l["planes"], w, 2);
    e.planes = {toWhole<int>(planes[0], item(w, 0)), toWhole<int>(planes[1], item(w, 1))};
  }
  if (l.contains("normals")) {
    const std::string w = field(where, "normals");
    const json& normals = listAt(l["normals"], w, 2);
    e.normals = {toVec(normals[0], item(w, 0)), toVec(normals[1], item(w, 1))};
  }
  e.angle_deg = optional(l, where, "angle_deg", 0.0);
  e.concave = optional(l, where, "concave", false);
  e.kept = optional(l, where, "kept", true);
  e.source = optional(l, where, "source", std::string("detected")) == "hand" ? edit::LineSource::Hand
                                                                             : edit::LineSource::Detected;
  e.name = optional(l, where, "name", std::string());
  e.edited = optional(l, where, "edited", false);
  e.detected_p0 = l.contains("detected_p0") ? toVec(l["detected_p0"], field(where, "detected_p0")) : e.p0;
  e.detected_p1 = l.contains("detected_p1") ? toVec(l["detected_p1"], field(where, "detected_p1")) : e.p1;
  e.origin = l.contains("origin") ? toWhole<int>(l["origin"], field(where, "origin")) : -1;
  if (!e.p0.allFinite() || !e.p1.allFinite()) throw Error(where + " has coordinates that are not numbers");
  return e;
}

std::vector<edit::EditableLine> linesFromJson(const json& j, const std::string& where) {
  std::vector<edit::EditableLine> out;
  const json& list = listAt(j, where);
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(lineFromJson(list[i], item(where, i)));
  return out;
}

json calibrationToJson(const calib::CalibrationFile& c) { return json::parse(calib::calibrationJson(c)); }

calib::CalibrationFile calibrationFromJson(const json& j) {
  calib::CalibrationFile c;
  const json& r = required(j, "calibration", "rotation");
  if (!r.is_array() || r.size() != 3) throw Error("calibration.rotation must be 3 rows of 3");
  for (std::size_t i = 0; i < 3; ++i)
    c.transform.rotation.row(int(i)) = toVec(r[i], item("calibration.rotation", i)).transpose();
  c.transform.translation = toVec(required(j, "calibration", "translation"), "calibration.translation");
  c.transform.scale = toNumber(optional(j, "calibration", "scale", json(1.0)), "calibration.scale");
  c.rms = toNumber(optional(j, "calibration", "rms", json(0.0)), "calibration.rms");
  // The same checks as the calibration YAML: the text goes through its reader.
  return calib::parseCalibrationText(calib::formatCalibrationYaml(c), "the session's calibration");
}

}  // namespace

std::string formatSessionJson(const SessionData& d, const QString& session_path) {
  const QDir base = QFileInfo(session_path).absoluteDir();
  json j;
  j["version"] = kVersion;
  json clouds = json::array();
  for (const auto& c : d.clouds)
    clouds.push_back({{"path", base.relativeFilePath(c.path).toStdString()},
                      {"bytes", c.bytes},
                      {"sha256", c.sha256.toStdString()},
                      {"scale", c.scale}});
  j["clouds"] = clouds;
  json config = json::object();
  for (const auto& p : configParams()) config[p.section()][p.name()] = paramToJson(p.get(d.config));
  j["config"] = config;
  j["detected"] = d.detected;
  json lines = json::array();
  for (const auto& l : d.lines) lines.push_back(lineToJson(l));
  json deleted = json::array();
  for (const auto& l : d.deleted) deleted.push_back(lineToJson(l));
  j["deleted"] = deleted;
  j["next_hand_uid"] = d.next_hand_uid;
  j["lines"] = lines;
  json paths = json::array();
  for (const auto& p : d.paths) {
    json points = json::array();
    for (const auto& q : p.points)
      points.push_back({q.position.x(), q.position.y(), q.position.z(), q.tangent.x(), q.tangent.y(), q.tangent.z(),
                        q.normal.x(), q.normal.y(), q.normal.z()});
    json o = {{"id", p.id}, {"name", p.name}, {"kept", p.kept}, {"points", points}};
    if (!p.kind.empty()) o["kind"] = p.kind;
    paths.push_back(std::move(o));
  }
  j["paths"] = paths;
  j["calibration"] = d.calibration ? calibrationToJson(*d.calibration) : json(nullptr);
  if (d.calibration && !d.calibration_path.isEmpty())
    j["calibration_path"] = base.relativeFilePath(d.calibration_path).toStdString();
  j["weld"] = weldToJson(d.weld);
  if (!d.original_path.isEmpty()) j["original_path"] = d.original_path.toStdString();
  if (d.camera.valid)
    j["camera"] = {{"position", d.camera.position},
                   {"focal_point", d.camera.focal_point},
                   {"view_up", d.camera.view_up},
                   {"view_angle", d.camera.view_angle}};
  else
    j["camera"] = nullptr;
  return j.dump(2) + "\n";
}

namespace {

// The config keys a session keeps, over the defaults; keys of another version
// are left at their defaults.
Config configFromJson(const json& sections) {
  if (!sections.is_object()) throw FieldError("config: expected an object, got " + aType(sections));
  Config config;
  for (const auto& [section, keys] : sections.items()) {
    if (!keys.is_object()) throw Error("config section '" + section + "' must be an object");
    for (const auto& [key, value] : keys.items()) {
      const ParamInfo* p = findParam(section + "." + key);
      if (!p) continue;
      const ParamValue v = paramFromJson(*p, value);
      p->check(v);
      p->set(config, v);
    }
  }
  validateConfig(config);
  return config;
}

OrientedPath pathFromJson(const json& p, const std::string& where) {
  OrientedPath path;
  path.id = toWhole<int>(required(p, where, "id"), field(where, "id"));
  path.name = optional(p, where, "name", std::string());
  path.kept = optional(p, where, "kept", true);
  path.kind = optional(p, where, "kind", std::string());
  if (!path.kind.empty() && path.kind != "circle" && path.kind != "ellipse")
    throw Error(field(where, "kind") + ": '" + path.kind +
                "' is not a kind of path (a curve's is circle or ellipse; a colour path has none)");
  const std::string w = field(where, "points");
  const json& points = listAt(required(p, where, "points"), w);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const json& q = points[i];
    const std::string at = item(w, i);
    if (!q.is_array() || q.size() != 9) throw Error(at + ": a path sample must be 9 numbers (x y z tx ty tz nx ny nz)");
    double v[9];
    for (std::size_t k = 0; k < 9; ++k) v[k] = toNumber(q[k], item(at, k));
    OrientedPoint s;
    s.position = {v[0], v[1], v[2]};
    s.tangent = {v[3], v[4], v[5]};
    s.normal = {v[6], v[7], v[8]};
    if (!s.position.allFinite() || !s.tangent.allFinite() || !s.normal.allFinite())
      throw Error(at + ": a path sample has values that are not numbers");
    if (s.tangent.norm() < 1e-6 || s.normal.norm() < 1e-6)
      throw Error(at + ": a path sample's tangent or normal is zero (they are unit vectors)");
    path.points.push_back(s);
  }
  if (path.points.size() < 2) throw Error(w + ": a path needs at least 2 samples");
  if (pathLength(path.points) < 1e-6) throw Error(w + ": all the path's samples are at one point");
  if (path.id < 0) throw Error(field(where, "id") + ": a path's id must not be negative");
  if ((path.id >= kCurvePathIdBase) != !path.kind.empty())
    throw Error(field(where, "id") + ": " + std::to_string(path.id) +
                (path.kind.empty() ? " is a curve's id (from 1000), but the path has no kind"
                                   : " is a colour path's id (below 1000), but the path is a " + path.kind));
  return path;
}

CameraState cameraFromJson(const json& c) {
  using Point = std::array<double, 3>;
  CameraState camera;
  camera.valid = true;
  camera.position = as<Point>(required(c, "camera", "position"), "camera.position");
  camera.focal_point = as<Point>(required(c, "camera", "focal_point"), "camera.focal_point");
  camera.view_up = as<Point>(required(c, "camera", "view_up"), "camera.view_up");
  camera.view_angle = as<double>(required(c, "camera", "view_angle"), "camera.view_angle");
  return camera;
}

QString pathFrom(const QDir& base, const json& j, const std::string& where) {
  return QDir::cleanPath(base.absoluteFilePath(QString::fromStdString(as<std::string>(j, where))));
}

std::vector<CloudSource> cloudsFromJson(const json& j, const QDir& base) {
  if (!j.is_array()) throw Error("not a valid Seamline session: 'clouds' must be a list of clouds");
  std::vector<CloudSource> clouds;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& c = j[i];
    const std::string where = item("clouds", i);
    CloudSource s;
    s.path = pathFrom(base, required(c, where, "path"), field(where, "path"));
    s.bytes = toWhole<qint64>(required(c, where, "bytes"), field(where, "bytes"));
    s.sha256 = QByteArray::fromStdString(as<std::string>(required(c, where, "sha256"), field(where, "sha256")));
    // Sessions before the scale was kept have none: their clouds were opened as they are.
    s.scale = c.contains("scale") ? toNumber(c["scale"], field(where, "scale")) : 1;
    if (!(s.scale > 0) || !std::isfinite(s.scale)) throw Error(field(where, "scale") + " must be a number above 0");
    clouds.push_back(s);
  }
  return clouds;
}

// Everything after the version, each field named by its path when it is wrong.
SessionData sessionFromJson(const json& j, const QDir& base) {
  SessionData d;
  d.clouds = cloudsFromJson(required(j, "", "clouds"), base);
  if (j.contains("config")) d.config = configFromJson(j["config"]);
  d.detected = optional(j, "", "detected", false);
  d.lines = linesFromJson(required(j, "", "lines"), "lines");
  if (j.contains("deleted")) d.deleted = linesFromJson(j["deleted"], "deleted");
  d.next_hand_uid =
      j.contains("next_hand_uid") ? toWhole<int>(j["next_hand_uid"], "next_hand_uid") : edit::kHandUidBase;
  if (j.contains("paths")) {
    const json& paths = listAt(j["paths"], "paths");
    for (std::size_t i = 0; i < paths.size(); ++i) {
      d.paths.push_back(pathFromJson(paths[i], item("paths", i)));
      for (std::size_t k = 0; k + 1 < d.paths.size(); ++k)
        if (d.paths[k].id == d.paths.back().id)
          throw Error(field(item("paths", i), "id") + ": " + std::to_string(d.paths.back().id) +
                      " is the id of an earlier path too");
    }
  }
  if (j.contains("calibration") && !j["calibration"].is_null()) {
    d.calibration = calibrationFromJson(j["calibration"]);
    if (j.contains("calibration_path")) d.calibration_path = pathFrom(base, j["calibration_path"], "calibration_path");
  }
  if (j.contains("weld")) d.weld = reading("weld", [&] { return weldFromJson(j["weld"]); });
  if (j.contains("original_path"))
    d.original_path = QString::fromStdString(as<std::string>(j["original_path"], "original_path"));
  if (j.contains("camera") && !j["camera"].is_null()) d.camera = cameraFromJson(j["camera"]);
  return d;
}

}  // namespace

SessionData parseSessionJson(const std::string& text, const QString& session_path) {
  const std::string name = session_path.toStdString();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception&) {
    throw Error("'" + name + "' is not a Seamline session (not JSON)");
  }
  if (!j.is_object() || !j.contains("version")) throw Error("'" + name + "' is not a Seamline session (no version)");
  // Compared as JSON numbers: get<int> would read 4294967297 as 1.
  if (!j["version"].is_number_integer() || j["version"] != kVersion)
    throw Error("'" + name + "' is a session of version " + j["version"].dump() + "; this Seamline reads version " +
                std::to_string(kVersion));
  try {
    return sessionFromJson(j, QFileInfo(session_path).absoluteDir());
  } catch (const FieldError& e) {
    throw Error("'" + name + "' is not a valid Seamline session: " + e.what());
  } catch (const json::exception& e) {
    throw Error("'" + name + "' is not a valid Seamline session: " + plainJsonError(e));
  } catch (const Error& e) {
    throw Error("'" + name + "': " + e.what());
  }
}

void writeSessionFile(const SessionData& data, const QString& path) {
  const std::string text = formatSessionJson(data, path);
  writeFileAtomically(path.toStdString(), [&](std::ostream& o) { o << text; });
}

SessionData readSessionFile(const QString& path) {
  if (QFileInfo(path).isDir()) throw Error("'" + path.toStdString() + "' is a folder, not a session file");
  return parseSessionJson(readTextFile(path.toStdString()), path);
}

QByteArray fileSha256(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw Error("cannot read '" + path.toStdString() + "': " + f.errorString().toStdString());
  QCryptographicHash hash(QCryptographicHash::Sha256);
  if (!hash.addData(&f)) throw Error("cannot read '" + path.toStdString() + "'");
  return hash.result().toHex();
}

}  // namespace seamline::app
