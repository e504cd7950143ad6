#pragma once
// The description of every config key, as one table: it drives the YAML loader
// and writer, validation, the stage a change re-runs from, and the workbench's
// parameter panel. config/default.yaml is this table written out (a test keeps
// the two equal).
#include <Eigen/Core>

#include <string>
#include <variant>
#include <vector>

#include "core/config.h"

namespace seamline {

enum class ParamKind {
  Bool,
  Int,  // whole number (also seeds)
  Real,
  Range,     // [min, max] of reals
  IntRange,  // [min, max] of whole numbers (colour limits)
  Vector3,
  Choice,  // one of `choices`
};

// A key's value. Whole numbers are long long, choices their name.
using ParamValue = std::variant<bool, long long, double, Range, IntRange, Eigen::Vector3d, std::string>;

enum class Pipeline { Edges, Seam, Sim, Torch };  // Sim and Torch re-run no detection

struct ParamInfo {
  std::string key;  // "planes.voxel_size"
  ParamKind kind = ParamKind::Real;
  std::string unit;  // "m", "deg", "m^2", "px" or "" (a count, a fraction, a choice)
  // Allowed values: of the number, of each end of a range, of each component.
  double min = 0, max = 0;
  bool min_exclusive = false;   // the value must be greater than min
  bool zero_means_off = false;  // 0 is allowed too (a switch: "0 = off" or "0 = automatic")
  bool wraps = false;           // an IntRange whose min may exceed max (hue around red)
  std::string help;             // one line, for the YAML comment and the tooltip
  std::vector<std::string> choices;
  Pipeline pipeline = Pipeline::Edges;
  int stage = 0;  // the first EdgeStage / SeamStage that reads the key
  ParamValue (*get)(const Config&) = nullptr;
  void (*set)(Config&, const ParamValue&) = nullptr;

  std::string section() const { return key.substr(0, key.find('.')); }
  std::string name() const { return key.substr(key.find('.') + 1); }
  // "m, greater than 0 and at most 1" (what a user may type), for messages and tooltips.
  std::string describeLimits() const;
  // Throws Error naming the key when `v` is not an allowed value of this key.
  void check(const ParamValue& v) const;
};

struct SectionInfo {
  std::string name;  // "planes"
  std::string help;  // "step 3: RANSAC planes on a voxel subsample, ..."
};

// Every key, in the order of config/default.yaml.
const std::vector<ParamInfo>& configParams();
const std::vector<SectionInfo>& configSections();
// nullptr for an unknown key.
const ParamInfo* findParam(const std::string& key);

// The YAML of `config` with every key and its comment (the format of config/default.yaml).
std::string formatConfigYaml(const Config& config);
// Written atomically.
void saveConfigFile(const Config& config, const std::string& path);

// The first stage whose keys differ between `before` and `after` (None when equal).
EdgeStage firstAffectedStage(const EdgeConfig& before, const EdgeConfig& after);
SeamStage firstAffectedSeamStage(const SeamParams& before, const SeamParams& after);

// "0.005", "-.inf", "[160, 180]", "points": the YAML spelling of a value.
std::string formatParamValue(const ParamValue& v);
// The same for a person (logs, undo texts, tooltips): reals to 7 significant
// digits (0.5984, not 0.5983999999999999), open limits as inf and -inf.
std::string describeParamValue(const ParamValue& v);

}  // namespace seamline
