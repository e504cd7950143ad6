#include "core/config.h"

#include <functional>
#include <map>

#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline {

namespace {

using Setter = std::function<void(const YAML::Node&, Config&)>;

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

[[noreturn]] void typeError(const std::string& key, const std::string& want, const YAML::Node& n) {
  throw Error("config key '" + key + "' must be " + want + ", got " + describe(n));
}

double toDouble(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) typeError(key, "a number", n);
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    typeError(key, "a number", n);
  }
}

long long toInt(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) typeError(key, "a whole number", n);
  try {
    return n.as<long long>();
  } catch (const YAML::Exception&) {
    typeError(key, "a whole number", n);
  }
}

bool toBool(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) typeError(key, "true or false", n);
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    typeError(key, "true or false", n);
  }
}

std::string toString(const std::string& key, const YAML::Node& n) {
  if (!n.IsScalar()) typeError(key, "a word", n);
  return n.Scalar();
}

Range toRange(const std::string& key, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 2) typeError(key, "a list of two numbers [min, max]", n);
  return Range{toDouble(key, n[0]), toDouble(key, n[1])};
}

IntRange toIntRange(const std::string& key, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 2) typeError(key, "a list of two whole numbers [min, max]", n);
  return IntRange{static_cast<int>(toInt(key, n[0])), static_cast<int>(toInt(key, n[1]))};
}

Eigen::Vector3d toVector3(const std::string& key, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 3) typeError(key, "a list of three numbers [x, y, z]", n);
  return {toDouble(key, n[0]), toDouble(key, n[1]), toDouble(key, n[2])};
}

// One entry per key; the table is the single place that knows the YAML names.
std::map<std::string, Setter> makeSetters() {
  std::map<std::string, Setter> s;
#define SL_BIND(KEY, FIELD, CONV) \
  s[KEY] = [](const YAML::Node& n, Config& c) { c.FIELD = CONV(KEY, n); }
#define SL_BIND_CAST(KEY, FIELD, CONV, TYPE) \
  s[KEY] = [](const YAML::Node& n, Config& c) { c.FIELD = static_cast<TYPE>(CONV(KEY, n)); }
  SL_BIND("passthrough.enabled", edges.passthrough.enabled, toBool);
  SL_BIND("passthrough.x", edges.passthrough.x, toRange);
  SL_BIND("passthrough.y", edges.passthrough.y, toRange);
  SL_BIND("passthrough.z", edges.passthrough.z, toRange);
  SL_BIND("passthrough.max_range", edges.passthrough.max_range, toDouble);
  SL_BIND("planes.voxel_size", edges.planes.voxel_size, toDouble);
  SL_BIND("planes.distance_threshold", edges.planes.distance_threshold, toDouble);
  SL_BIND("planes.normal_tolerance_deg", edges.planes.normal_tolerance_deg, toDouble);
  SL_BIND_CAST("planes.hypotheses", edges.planes.hypotheses, toInt, int);
  SL_BIND_CAST("planes.score_samples", edges.planes.score_samples, toInt, int);
  SL_BIND("planes.sample_radius", edges.planes.sample_radius, toDouble);
  SL_BIND("planes.min_area", edges.planes.min_area, toDouble);
  SL_BIND_CAST("planes.max_planes", edges.planes.max_planes, toInt, int);
  SL_BIND("planes.min_remaining_fraction", edges.planes.min_remaining_fraction, toDouble);
  SL_BIND_CAST("planes.refine_iterations", edges.planes.refine_iterations, toInt, int);
  SL_BIND_CAST("planes.seed", edges.planes.seed, toInt, std::uint64_t);
  SL_BIND("outliers.enabled", edges.outliers.enabled, toBool);
  SL_BIND("outliers.min_component_area", edges.outliers.min_component_area, toDouble);
  SL_BIND("merge.enabled", edges.merge.enabled, toBool);
  SL_BIND("merge.max_angle_deg", edges.merge.max_angle_deg, toDouble);
  SL_BIND("merge.max_distance", edges.merge.max_distance, toDouble);
  SL_BIND("merge.min_overlap", edges.merge.min_overlap, toDouble);
  SL_BIND("merge.refit", edges.merge.refit, toBool);
  SL_BIND("adjacency.method", edges.adjacency.method, toString);
  SL_BIND("adjacency.kf", edges.adjacency.kf, toDouble);
  SL_BIND("adjacency.near_distance", edges.adjacency.near_distance, toDouble);
  SL_BIND_CAST("adjacency.min_points", edges.adjacency.min_points, toInt, int);
  SL_BIND("lines.min_plane_angle_deg", edges.lines.min_plane_angle_deg, toDouble);
  SL_BIND("lines.min_length", edges.lines.min_length, toDouble);
  SL_BIND("lines.max_gap", edges.lines.max_gap, toDouble);
  SL_BIND("lines.duplicate_angle_deg", edges.lines.duplicate_angle_deg, toDouble);
  SL_BIND("lines.duplicate_distance", edges.lines.duplicate_distance, toDouble);
  SL_BIND("corners.enabled", edges.corners.enabled, toBool);
  SL_BIND("corners.max_distance", edges.corners.max_distance, toDouble);
  SL_BIND("corners.min_angle_deg", edges.corners.min_angle_deg, toDouble);
  SL_BIND("viewpoint.from_file", edges.viewpoint.from_file, toBool);
  SL_BIND("viewpoint.position", edges.viewpoint.position, toVector3);
  SL_BIND("sim.sensor", sim.sensor, toString);
  SL_BIND_CAST("sim.width", sim.width, toInt, int);
  SL_BIND_CAST("sim.height", sim.height, toInt, int);
  SL_BIND("sim.focal_px", sim.focal_px, toDouble);
  SL_BIND("sim.distance", sim.distance, toDouble);
  SL_BIND("sim.azimuth_deg", sim.azimuth_deg, toDouble);
  SL_BIND("sim.elevation_deg", sim.elevation_deg, toDouble);
  SL_BIND("sim.table", sim.table, toBool);
  SL_BIND("sim.flying_pixel_rate", sim.flying_pixel_rate, toDouble);
  SL_BIND("sim.outlier_rate", sim.outlier_rate, toDouble);
  SL_BIND("sim.marker", sim.marker, toString);
  SL_BIND("seam.color_space", seam.color_space, toString);
  SL_BIND("seam.hue", seam.hue, toIntRange);
  SL_BIND("seam.sat", seam.sat, toIntRange);
  SL_BIND("seam.val", seam.val, toIntRange);
  SL_BIND("seam.red", seam.red, toIntRange);
  SL_BIND("seam.green", seam.green, toIntRange);
  SL_BIND("seam.blue", seam.blue, toIntRange);
  SL_BIND("seam.clip_distance", seam.clip_distance, toDouble);
  SL_BIND_CAST("seam.min_blob_points", seam.min_blob_points, toInt, int);
  SL_BIND_CAST("seam.blob_gap_px", seam.blob_gap_px, toInt, int);
  SL_BIND_CAST("seam.blob", seam.blob, toInt, int);
  SL_BIND("seam.voxel_size", seam.voxel_size, toDouble);
  SL_BIND("seam.link_distance", seam.link_distance, toDouble);
  SL_BIND("seam.knot_spacing", seam.knot_spacing, toDouble);
  SL_BIND("seam.smoothing", seam.smoothing, toDouble);
  SL_BIND_CAST("seam.points", seam.points, toInt, int);
  SL_BIND("seam.step", seam.step, toDouble);
  SL_BIND("seam.normal_radius", seam.normal_radius, toDouble);
  SL_BIND_CAST("sim.seed", sim.seed, toInt, std::uint64_t);
#undef SL_BIND
#undef SL_BIND_CAST
  return s;
}

void apply(const YAML::Node& node, const std::string& prefix, const std::map<std::string, Setter>& setters,
           Config& config, std::vector<std::string>* warnings, const std::string& name) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    const auto it = setters.find(key);
    if (it != setters.end()) {
      it->second(kv.second, config);
    } else if (kv.second.IsMap()) {
      apply(kv.second, key, setters, config, warnings, name);
    } else if (warnings) {
      warnings->push_back(name + ": unknown config key '" + key + "' ignored");
    }
  }
}

}  // namespace

Config parseConfigText(const std::string& text, const std::string& name, Config base,
                       std::vector<std::string>* warnings) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error("config '" + name + "' is not valid YAML: " + e.msg + " (line " +
                std::to_string(e.mark.line + 1) + ")");
  }
  if (root.IsNull()) return base;
  if (!root.IsMap()) throw Error("config '" + name + "' must be a map of sections (passthrough:, planes:, ...)");
  static const auto setters = makeSetters();
  apply(root, "", setters, base, warnings, name);
  validateConfig(base);
  return base;
}

Config loadConfigFile(const std::string& path, Config base, std::vector<std::string>* warnings) {
  return parseConfigText(readTextFile(path), path, std::move(base), warnings);
}

void validateSeamParams(const SeamParams& s) {
  auto limits = [](const char* key, const IntRange& r, int hi, bool wraps) {
    if (r.min < 0 || r.max < 0 || r.min > hi || r.max > hi)
      throw Error(std::string("seam limits '") + key + "' must be within 0-" + std::to_string(hi) + ", got " +
                  std::to_string(r.min) + ":" + std::to_string(r.max));
    if (!wraps && r.min > r.max)
      throw Error(std::string("seam limits '") + key + "' are inverted (" + std::to_string(r.min) + ":" +
                  std::to_string(r.max) + "); only hue may wrap around red");
  };
  limits("hue", s.hue, 180, true);
  limits("sat", s.sat, 255, false);
  limits("val", s.val, 255, false);
  limits("red", s.red, 255, false);
  limits("green", s.green, 255, false);
  limits("blue", s.blue, 255, false);
  if (s.color_space != "hsv" && s.color_space != "rgb")
    throw Error("config key 'seam.color_space' must be hsv or rgb; got '" + s.color_space + "'");
  if (s.clip_distance < 0) throw Error("config key 'seam.clip_distance' must be 0 (off) or more");
  if (!(s.voxel_size > 0) || !(s.link_distance > 0) || !(s.knot_spacing > 0) || !(s.normal_radius > 0))
    throw Error("config keys seam.voxel_size, link_distance, knot_spacing and normal_radius must be greater than 0");
  if (s.points < 2 || s.points > 100000) throw Error("config key 'seam.points' must be 2 to 100000");
  if (s.blob_gap_px < 1 || s.blob_gap_px > 50) throw Error("config key 'seam.blob_gap_px' must be 1 to 50");
  if (s.step < 0 || s.smoothing < 0 || s.blob < 0 || s.min_blob_points < 1)
    throw Error("config keys seam.step, smoothing and blob must not be negative, min_blob_points at least 1");
}

void validateConfig(const Config& c) {
  auto range = [](const char* key, const Range& r) {
    if (!(r.min <= r.max))
      throw Error(std::string("config key '") + key + "': min (" + std::to_string(r.min) +
                  ") is greater than max (" + std::to_string(r.max) + ")");
  };
  auto positive = [](const char* key, double v) {
    if (!(v > 0)) throw Error(std::string("config key '") + key + "' must be greater than 0, got " + std::to_string(v));
  };
  const auto& e = c.edges;
  range("passthrough.x", e.passthrough.x);
  range("passthrough.y", e.passthrough.y);
  range("passthrough.z", e.passthrough.z);
  positive("passthrough.max_range", e.passthrough.max_range);
  positive("planes.voxel_size", e.planes.voxel_size);
  positive("planes.distance_threshold", e.planes.distance_threshold);
  positive("planes.hypotheses", e.planes.hypotheses);
  positive("planes.score_samples", e.planes.score_samples);
  positive("planes.sample_radius", e.planes.sample_radius);
  positive("planes.min_area", e.planes.min_area);
  positive("planes.max_planes", e.planes.max_planes);
  if (e.planes.min_remaining_fraction < 0 || e.planes.min_remaining_fraction >= 1)
    throw Error("config key 'planes.min_remaining_fraction' must be in [0, 1)");
  if (e.planes.refine_iterations < 0) throw Error("config key 'planes.refine_iterations' must be 0 or more");
  positive("merge.max_distance", e.merge.max_distance);
  positive("adjacency.near_distance", e.adjacency.near_distance);
  positive("adjacency.kf", e.adjacency.kf);
  if (e.adjacency.method != "points" && e.adjacency.method != "kf" && e.adjacency.method != "both" &&
      e.adjacency.method != "all")
    throw Error("config key 'adjacency.method' must be points, kf, both or all; got '" + e.adjacency.method + "'");
  positive("lines.min_length", e.lines.min_length);
  positive("lines.max_gap", e.lines.max_gap);
  positive("corners.max_distance", e.corners.max_distance);
  validateSeamParams(c.seam);
  const auto& s = c.sim;
  if (s.sensor != "kinect" && s.sensor != "d435" && s.sensor != "ideal")
    throw Error("config key 'sim.sensor' must be kinect, d435 or ideal; got '" + s.sensor + "'");
  if (s.width < 16 || s.height < 16 || s.width > 8192 || s.height > 8192)
    throw Error("config keys 'sim.width' and 'sim.height' must be 16 to 8192 pixels");
  positive("sim.distance", s.distance);
  if (s.marker != "red" && s.marker != "green" && s.marker != "blue" && s.marker != "gold")
    throw Error("config key 'sim.marker' must be red, green, blue or gold; got '" + s.marker + "'");
  if (s.focal_px < 0) throw Error("config key 'sim.focal_px' must be 0 (sensor default) or more");
}

}  // namespace seamline
