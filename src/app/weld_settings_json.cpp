#include "app/weld_settings_json.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "app/seam_paths.h"
#include "core/errors.h"

namespace seamline::app {

namespace {

using json = nlohmann::json;

json poseToJson(const poses::PoseOptions& o) {
  return {{"work_angle_deg", o.work_angle_deg},
          {"travel_angle_deg", o.travel_angle_deg},
          {"step", o.step},
          {"standoff", o.standoff},
          {"retreat_standoff", o.retreat_standoff}};
}

double numberAt(const json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw Error(where + ": '" + key + "' must be a number");
  return j[key].get<double>();
}

poses::PoseOptions poseFromJson(const json& j, const poses::PoseOptions& fallback, const std::string& where) {
  if (!j.is_object()) throw Error(where + " must be an object");
  poses::PoseOptions o;
  o.work_angle_deg = numberAt(j, "work_angle_deg", fallback.work_angle_deg, where);
  o.travel_angle_deg = numberAt(j, "travel_angle_deg", fallback.travel_angle_deg, where);
  o.step = numberAt(j, "step", fallback.step, where);
  o.standoff = numberAt(j, "standoff", fallback.standoff, where);
  o.retreat_standoff = numberAt(j, "retreat_standoff", fallback.retreat_standoff, where);
  try {
    poses::validatePoseOptions(o);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  return o;
}

std::string textAt(const json& j, const char* key, const std::string& fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_string()) throw Error(std::string("weld program: '") + key + "' must be a word");
  return j[key].get<std::string>();
}

poses::ProgramOptions programFromJson(const json& j) {
  if (!j.is_object()) throw Error("weld program must be an object");
  poses::ProgramOptions o;
  const std::string w = "weld program";
  o.name = textAt(j, "name", o.name);
  o.tool = textAt(j, "tool", o.tool);
  o.wobj = textAt(j, "wobj", o.wobj);
  o.weld_speed = numberAt(j, "weld_speed", o.weld_speed, w);
  o.approach_speed = numberAt(j, "approach_speed", o.approach_speed, w);
  o.air_speed = numberAt(j, "air_speed", o.air_speed, w);
  o.blend = numberAt(j, "blend", o.blend, w);
  try {
    poses::validateProgramOptions(o);
  } catch (const Error& e) {
    throw Error(w + ": " + e.what());
  }
  return o;
}

}  // namespace

json weldToJson(const WeldSettings& weld) {
  json seams = json::array();
  for (const auto& [uid, s] : weld.seams) {
    json j = poseToJson(s.pose);
    // A path's settings name the path (app/seam_paths.h keys them apart from the lines).
    if (uid >= kPathSeamKeyBase)
      j["path"] = uid - kPathSeamKeyBase;
    else
      j["line"] = uid;
    j["reverse"] = s.reverse;
    seams.push_back(j);
  }
  const poses::ProgramOptions& p = weld.program;
  return {{"defaults", poseToJson(weld.defaults)},
          {"seams", seams},
          {"program",
           {{"name", p.name},
            {"tool", p.tool},
            {"wobj", p.wobj},
            {"weld_speed", p.weld_speed},
            {"approach_speed", p.approach_speed},
            {"air_speed", p.air_speed},
            {"blend", p.blend}}}};
}

WeldSettings weldFromJson(const json& j) {
  if (!j.is_object()) throw Error("'weld' must be an object");
  WeldSettings w;
  if (j.contains("defaults")) w.defaults = poseFromJson(j["defaults"], w.defaults, "weld defaults");
  if (j.contains("seams")) {
    if (!j["seams"].is_array()) throw Error("weld seams must be a list");
    for (const json& s : j["seams"]) {
      if (s.is_object() && s.contains("path") && s.contains("line"))
        throw Error("a weld seam names a line and a path; it is the settings of one of them");
      const char* key = s.is_object() && s.contains("path") ? "path" : "line";
      if (!s.is_object() || !s.contains(key) || !s[key].is_number_integer())
        throw Error("each of the weld seams needs its line's id ('line', a whole number) or its path's ('path')");
      const long long id = s[key].get<long long>();
      if (id < 0 || id >= kPathSeamKeyBase) throw Error(std::string("a weld seam's ") + key + " id is out of range");
      const long long uid = key[0] == 'p' ? id + kPathSeamKeyBase : id;
      const std::string where = std::string("the weld settings of ") + key + " " + std::to_string(id);
      poses::SeamSettings settings;
      settings.pose = poseFromJson(s, w.defaults, where);
      if (s.contains("reverse") && !s["reverse"].is_boolean()) throw Error(where + ": 'reverse' must be true or false");
      settings.reverse = s.value("reverse", false);
      w.seams[static_cast<int>(uid)] = settings;
    }
  }
  if (j.contains("program")) w.program = programFromJson(j["program"]);
  return w;
}

}  // namespace seamline::app
