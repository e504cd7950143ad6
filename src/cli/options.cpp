#include "cli/options.h"

#include "core/cloud_checks.h"
#include "core/errors.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace seamline::cli {

namespace {

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool parseDouble(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno == 0 && std::isfinite(v);
}

// Digits only (no sign, no spaces, no hex): what a person types for a count.
bool parseWhole(const std::string& text, long long& v) {
  if (text.empty() || text.size() > 19) return false;
  const bool negative = text[0] == '-';
  const std::string digits = negative ? text.substr(1) : text;
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  v = std::strtoll(text.c_str(), nullptr, 10);
  return errno == 0;
}

}  // namespace

CLI::Validator number(double lo, double hi, const std::string& unit) {
  const std::string desc = "[" + show(lo) + ", " + show(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!parseDouble(text, v)) return "'" + text + "' is not a number";
        if (v < lo || v > hi) return "'" + text + "' is not in " + desc;
        return "";
      },
      desc);
}

CLI::Validator numberBetween(double lo, double hi, const std::string& unit) {
  const std::string desc = "(" + show(lo) + ", " + show(hi) + ")" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!parseDouble(text, v)) return "'" + text + "' is not a number";
        if (!(v > lo && v < hi)) return "'" + text + "' is not in " + desc;
        return "";
      },
      desc);
}

CLI::Validator numberAbove(double lo, double hi, const std::string& unit) {
  const std::string desc = "(" + show(lo) + ", " + show(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        if (!parseDouble(text, v)) return "'" + text + "' is not a number";
        if (!(v > lo) || v > hi) return "'" + text + "' is not in " + desc;
        return "";
      },
      desc);
}

CLI::Validator wholeNumber(long long lo, long long hi) {
  const std::string desc = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long v = 0;
        if (!parseWhole(text, v)) return "'" + text + "' is not a whole number";
        if (v < lo || v > hi) return "'" + text + "' is not a whole number from " + desc;
        return "";
      },
      desc);
}

IntRange parseIntRange(const std::string& text) {
  const auto colon = text.find(':');
  long long lo = -1, hi = -1;
  if (colon == std::string::npos || !parseWhole(text.substr(0, colon), lo) || !parseWhole(text.substr(colon + 1), hi))
    throw UsageError("'" + text + "' is not LO:HI (two whole numbers, e.g. 160:180)");
  return IntRange{static_cast<int>(lo), static_cast<int>(hi)};
}

CLI::Validator intRange(int max, bool wraps) {
  const std::string desc =
      "LO:HI, each 0-" + std::to_string(max) + (wraps ? ", LO > HI wraps around red" : ", LO <= HI");
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const auto colon = text.find(':');
        long long lo = -1, hi = -1;
        if (colon == std::string::npos || !parseWhole(text.substr(0, colon), lo) ||
            !parseWhole(text.substr(colon + 1), hi))
          return "'" + text + "' is not LO:HI (two whole numbers, e.g. 160:180)";
        if (lo < 0 || hi < 0 || lo > max || hi > max)
          return "'" + text + "': each limit must be 0 to " + std::to_string(max);
        if (!wraps && lo > hi) return "'" + text + "' is inverted (LO must not be above HI)";
        return "";
      },
      desc);
}

std::pair<int, int> parseResolution(const std::string& text) {
  const auto x = text.find('x');
  long long w = 0, h = 0;
  if (x == std::string::npos || !parseWhole(text.substr(0, x), w) || !parseWhole(text.substr(x + 1), h))
    throw UsageError("'" + text + "' is not WxH, e.g. 640x480");
  return {static_cast<int>(w), static_cast<int>(h)};
}

CLI::Validator resolution() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto x = text.find('x');
        long long w = 0, h = 0;
        if (x == std::string::npos || !parseWhole(text.substr(0, x), w) || !parseWhole(text.substr(x + 1), h))
          return "'" + text + "' is not WxH, e.g. 640x480";
        if (w < 16 || h < 16 || w > 8192 || h > 8192)
          return "'" + text + "': width and height must be 16 to 8192 pixels";
        return "";
      },
      "WxH, 16-8192 px each");
}

namespace {
template <class E> std::vector<std::string> wordsOf() {
  return std::vector<std::string>(EnumNames<E>::names.begin(), EnumNames<E>::names.end());
}
template <class E> E valueOf(const std::string& word, const char* option) {
  const auto v = parseEnum<E>(word);
  if (!v) throw UsageError(std::string(option) + " must be " + enumChoices<E>() + ", got '" + word + "'");
  return *v;
}
}  // namespace

std::vector<std::string> sensorWords() { return wordsOf<SensorKind>(); }
void setSensor(SimParams& sim, const std::string& word) { sim.sensor = valueOf<SensorKind>(word, "--sensor"); }
std::string sensorWord(const SimParams& sim) { return enumName(sim.sensor); }

std::vector<std::string> markerWords() { return wordsOf<MarkerColour>(); }
void setMarker(SimParams& sim, const std::string& word) { sim.marker = valueOf<MarkerColour>(word, "--marker"); }
std::string markerWord(const SimParams& sim) { return enumName(sim.marker); }

void useHsv(SeamParams& seam) { seam.color_space = ColorSpace::Hsv; }

std::string rangeText(const IntRange& r) { return std::to_string(r.min) + ":" + std::to_string(r.max); }

Config loadConfigOption(const std::string& path) {
  Config c;
  if (path.empty()) return c;
  std::vector<std::string> warnings;
  c = loadConfigFile(path, c, &warnings);
  for (const auto& w : warnings) std::cerr << "seamline-cli: warning: " << w << "\n";
  return c;
}

std::optional<SimilarityTransform> robotFrameMap(const PointCloud& cloud, const std::string& cloud_name,
                                                 const SimilarityTransform* calibration) {
  if (cloud.robot_frame && calibration)
    throw Error("'" + cloud_name + "' is in the robot base already (written by merge): leave --calibration out");
  if (calibration) return *calibration;
  if (cloud.robot_frame) return SimilarityTransform{};
  return std::nullopt;
}

PointCloud loadOneWithScaleOption(const std::string& path, double scale) {
  try {
    return loadCloudInMetres(path, CloudLoadOptions{scale});
  } catch (const NotInMetresError& e) {
    throw Error(std::string(e.what()) + "; on the command line: --scale 0.001");
  }
}

LoadedClouds loadWithScaleOption(const std::vector<std::string>& paths, double scale, Progress* progress) {
  try {
    return loadClouds(paths, CloudLoadOptions{scale}, progress);
  } catch (const NotInMetresError& e) {
    throw Error(std::string(e.what()) + "; on the command line: --scale 0.001");
  }
}

}  // namespace seamline::cli
