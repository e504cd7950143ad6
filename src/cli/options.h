#pragma once
// What the subcommands share: CLI11 validators with the ranges of the flags, and
// the mapping of the words the command line takes to config values.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/cloud_loading.h"
#include "core/config.h"
#include "core/types.h"

namespace seamline::cli {

// A mistake in the command line found after parsing: the CLI prints it and exits 2,
// like CLI11's own parse errors.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& m) : std::runtime_error(m) {}
};

// Runs a parsed subcommand; returns the exit code. Errors are thrown (Error -> 1).
using Command = std::function<int()>;

// A finite decimal number within [lo, hi] (CLI11's Range lets NaN through).
CLI::Validator number(double lo, double hi, const std::string& unit = "");
// A decimal number strictly between lo and hi.
CLI::Validator numberBetween(double lo, double hi, const std::string& unit = "");
// A decimal number above lo (exclusive) and at most hi.
CLI::Validator numberAbove(double lo, double hi, const std::string& unit = "");
// A whole number within [lo, hi], without sign tricks: "-5" is no seed and
// "4294967326" no hue.
CLI::Validator wholeNumber(long long lo, long long hi);
// "LO:HI", whole numbers within [0, max]; LO > HI only when `wraps` (hue).
CLI::Validator intRange(int max, bool wraps);
IntRange parseIntRange(const std::string& text);
// "WxH", each 16 to 8192 pixels.
CLI::Validator resolution();
std::pair<int, int> parseResolution(const std::string& text);

// The config values the flags set. The config's fields may change type (words
// becoming enums); only these functions know how a word maps to a value.
std::vector<std::string> sensorWords();
void setSensor(SimParams& sim, const std::string& word);
std::string sensorWord(const SimParams& sim);
std::vector<std::string> markerWords();
void setMarker(SimParams& sim, const std::string& word);
std::string markerWord(const SimParams& sim);
// Limits given on the command line are HSV limits.
void useHsv(SeamParams& seam);
std::string rangeText(const IntRange& r);

// The config: built-in defaults (= config/default.yaml), then --config F.
// Warnings (unknown keys) go to stderr.
Config loadConfigOption(const std::string& path);

// The map to the robot frame for a cloud: the calibration's when one is given,
// the identity for a cloud in the robot base already (merge's output), none
// for a cloud in a sensor's frame. A calibration for a cloud in the robot base
// is an Error (it would be applied twice).
std::optional<SimilarityTransform> robotFrameMap(const PointCloud& cloud, const std::string& cloud_name,
                                                 const SimilarityTransform* calibration);

// loadClouds (core/cloud_loading.h, the workbench's policy too) with --scale
// (0: none given) and the command line's fix (--scale 0.001) in the units message.
LoadedClouds loadWithScaleOption(const std::vector<std::string>& paths, double scale, Progress* progress);
// One cloud so, not joined with others (merge moves each into the robot base first).
PointCloud loadOneWithScaleOption(const std::string& path, double scale);

}  // namespace seamline::cli
