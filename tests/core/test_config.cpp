#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/atomic_file.h"
#include "core/config.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "support/param_perturb.h"

namespace seamline {
namespace {

const std::string kDefaultYaml = std::string(SEAMLINE_SOURCE_DIR) + "/config/default.yaml";

std::string errorOf(const std::string& yaml) {
  try {
    parseConfigText(yaml, "t.yaml", Config{}, nullptr);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultYamlIsTheTableWrittenOut) {
  const std::string expected = formatConfigYaml(Config{});
  const std::string actual = readTextFile(kDefaultYaml);
  if (actual != expected) {
    const std::string out = std::filesystem::temp_directory_path() / "seamline-default.yaml";
    std::ofstream(out) << expected;
    FAIL() << "config/default.yaml differs from the parameter table; the table's version is in " << out
           << " (copy it over config/default.yaml if the table is right)";
  }
}

// What a person reads in the log and the undo texts: no YAML spellings (-.inf)
// and no binary-to-decimal noise (0.5983999999999999 is 598.4 mm / 1000).
TEST(Config, ValuesForPeopleAreShortAndPlain) {
  EXPECT_EQ(describeParamValue(598.4 / 1000), "0.5984");
  EXPECT_EQ(formatParamValue(598.4 / 1000), "0.5983999999999999") << "the file keeps the exact value";
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(describeParamValue(Range{-inf, 0.25}), "[-inf, 0.25]");
  EXPECT_EQ(describeParamValue(Eigen::Vector3d(0, 1.5, -2)), "[0, 1.5, -2]");
  EXPECT_EQ(describeParamValue(IntRange{160, 180}), "[160, 180]");
  EXPECT_EQ(describeParamValue(std::string("points")), "points");
}

TEST(Config, DefaultYamlLoadsToTheBuiltInDefaults) {
  // Loaded over a config where every key differs: each key must come from the file.
  Config odd;
  for (const auto& p : configParams()) p.set(odd, testing::perturbedValue(p, p.get(odd)));
  std::vector<std::string> warnings;
  const Config loaded = loadConfigFile(kDefaultYaml, odd, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  const Config def;
  for (const auto& p : configParams()) EXPECT_EQ(p.get(loaded), p.get(def)) << p.key;
}

TEST(Config, EveryKeyRoundTripsThroughTheWriter) {
  Config changed;
  for (const auto& p : configParams()) {
    const ParamValue v = testing::perturbedValue(p, p.get(changed));
    ASSERT_NE(v, p.get(changed)) << p.key << ": the perturbation must change the value";
    EXPECT_NO_THROW(p.check(v)) << p.key;
    p.set(changed, v);
  }
  std::vector<std::string> warnings;
  const Config back = parseConfigText(formatConfigYaml(changed), "written", Config{}, &warnings);
  EXPECT_TRUE(warnings.empty());
  for (const auto& p : configParams()) EXPECT_EQ(p.get(back), p.get(changed)) << p.key;
}

TEST(Config, TableHasUniqueKeysInKnownSectionsWithAccessors) {
  std::set<std::string> keys, sections;
  for (const auto& s : configSections()) sections.insert(s.name);
  for (const auto& p : configParams()) {
    EXPECT_TRUE(keys.insert(p.key).second) << "duplicate " << p.key;
    EXPECT_TRUE(sections.count(p.section())) << p.key;
    ASSERT_TRUE(p.get && p.set) << p.key;
    EXPECT_NO_THROW(p.check(p.get(Config{}))) << "the default of " << p.key << " is outside its limits";
    EXPECT_EQ(findParam(p.key), &p);
  }
  EXPECT_EQ(keys.size(), 109u) << "a key was added or removed: update this count and config/default.yaml";
  EXPECT_EQ(findParam("planes.nothing"), nullptr);
}

TEST(Config, OverridesAndWarnsOnUnknownKeys) {
  std::vector<std::string> warnings;
  const Config c =
      parseConfigText("planes:\n  voxel_size: 0.008\n  colour: red\nbogus: 1\n", "t.yaml", Config{}, &warnings);
  EXPECT_DOUBLE_EQ(c.edges.planes.voxel_size, 0.008);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("planes.colour"), std::string::npos);
  EXPECT_NE(warnings[1].find("bogus"), std::string::npos);
}

TEST(Config, WrongTypesNameTheKey) {
  EXPECT_NE(errorOf("planes:\n  voxel_size: fine\n").find("planes.voxel_size"), std::string::npos);
  EXPECT_THROW(parseConfigText("passthrough:\n  x: 3\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("planes:\n  hypotheses: 2.5\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("merge:\n  enabled: perhaps\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("[1, 2]", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("planes: {voxel_size: 0.1", "t", Config{}, nullptr), Error);
}

// The holes of issue 13, item 4: each is an error that names the key.
TEST(Config, SectionGivenAValueIsAnError) {
  const std::string e = errorOf("planes: 3\n");
  EXPECT_NE(e.find("'planes'"), std::string::npos) << e;
  EXPECT_NE(e.find("section"), std::string::npos) << e;
}

TEST(Config, HugeWholeNumbersAreNotTruncated) {
  const std::string e = errorOf("planes:\n  hypotheses: 10000000000\n");
  EXPECT_NE(e.find("planes.hypotheses"), std::string::npos) << e;
  EXPECT_NE(errorOf("planes:\n  seed: 99999999999999999999999\n").find("planes.seed"), std::string::npos);
  EXPECT_NE(errorOf("planes:\n  seed: -5\n").find("planes.seed"), std::string::npos);
  EXPECT_NE(errorOf("seam:\n  hue: [4294967326, 50]\n").find("seam.hue"), std::string::npos);
}

TEST(Config, ValuesOutsideTheirLimitsNameTheKey) {
  const std::pair<const char*, const char*> cases[] = {
      {"merge:\n  min_overlap: -5\n", "merge.min_overlap"},
      {"lines:\n  min_plane_angle_deg: -30\n", "lines.min_plane_angle_deg"},
      {"sim:\n  flying_pixel_rate: 7\n", "sim.flying_pixel_rate"},
      {"sim:\n  outlier_rate: -3\n", "sim.outlier_rate"},
      {"seam:\n  step: 1e-9\n", "seam.step"},
      {"planes:\n  voxel_size: -1\n", "planes.voxel_size"},
      {"planes:\n  voxel_size: .nan\n", "planes.voxel_size"},
      {"passthrough:\n  z: [1.0, 0.5]\n", "passthrough.z"},
      {"seam:\n  sat: [200, 100]\n", "seam.sat"},
      {"adjacency:\n  method: guess\n", "adjacency.method"},
      {"sim:\n  elevation_deg: 200\n", "sim.elevation_deg"},
  };
  for (const auto& [yaml, key] : cases) {
    const std::string e = errorOf(yaml);
    EXPECT_NE(e.find(key), std::string::npos) << yaml << " gave: '" << e << "'";
  }
  // The limits say what is allowed.
  EXPECT_NE(errorOf("merge:\n  min_overlap: -5\n").find("0.0 to 1.0"), std::string::npos)
      << errorOf("merge:\n  min_overlap: -5\n");
  // Switches at 0 stay allowed, the wrapping hue too.
  EXPECT_NO_THROW(parseConfigText("seam:\n  step: 0\n  clip_distance: 0\n  hue: [170, 10]\n", "t", Config{}, nullptr));
  const Config inf = parseConfigText("passthrough:\n  x: [-.inf, 0.5]\n", "t", Config{}, nullptr);
  EXPECT_TRUE(std::isinf(inf.edges.passthrough.x.min));
}

TEST(Config, EveryNumericKeyRejectsValuesBeyondItsLimits) {
  for (const auto& p : configParams()) {
    if (p.kind != ParamKind::Real && p.kind != ParamKind::Int) continue;
    const bool isInt = p.kind == ParamKind::Int;
    auto value = [&](double x) { return isInt ? ParamValue(static_cast<long long>(x)) : ParamValue(x); };
    if (!std::isinf(p.max)) {
      const ParamValue above = isInt ? ParamValue(static_cast<long long>(p.max) + 1)  // exact beyond 2^53
                                     : ParamValue(p.max + std::abs(p.max) * 0.01 + 1e-9);
      EXPECT_THROW(p.check(above), Error) << p.key;
    }
    if (!std::isinf(p.min) && !(p.zero_means_off && p.min <= 0)) {
      const double below = p.min_exclusive ? p.min : p.min - (isInt ? 1 : std::abs(p.min) * 0.01 + 1e-9);
      if (!(p.zero_means_off && below == 0)) {
        EXPECT_THROW(p.check(value(below)), Error) << p.key;
      }
    }
  }
}

TEST(Config, FolderOrMissingFileIsAnError) {
  EXPECT_THROW(loadConfigFile(std::filesystem::temp_directory_path().string(), Config{}, nullptr), Error);
  EXPECT_THROW(loadConfigFile("/nonexistent/seamline.yaml", Config{}, nullptr), Error);
}

TEST(Config, SavedConfigLoadsBack) {
  Config c;
  c.edges.planes.voxel_size = 0.0031;
  c.edges.adjacency.method = AdjacencyMethod::Both;
  c.seam.hue = {170, 10};
  const std::string path = std::filesystem::temp_directory_path() / "seamline-saved.yaml";
  saveConfigFile(c, path);
  const Config back = loadConfigFile(path, Config{}, nullptr);
  EXPECT_EQ(back.edges.planes.voxel_size, 0.0031);
  EXPECT_EQ(back.edges.adjacency.method, AdjacencyMethod::Both);
  EXPECT_EQ(back.seam.hue, (IntRange{170, 10}));
  std::filesystem::remove(path);
}

TEST(Config, FirstAffectedStageIsTheEarliestReader) {
  const EdgeConfig base;
  EXPECT_EQ(firstAffectedStage(base, base), EdgeStage::None);
  EdgeConfig c = base;
  c.lines.min_length = 0.03;
  EXPECT_EQ(firstAffectedStage(base, c), EdgeStage::Lines);
  c.merge.max_distance = 0.02;
  EXPECT_EQ(firstAffectedStage(base, c), EdgeStage::Merge);
  // Read by plane extraction too, not only by the full-resolution pass.
  c = base;
  c.planes.distance_threshold = 0.004;
  EXPECT_EQ(firstAffectedStage(base, c), EdgeStage::Planes);
  // Read by orientPlanes (planes stage) as well as by the lines and corners.
  c = base;
  c.adjacency.near_distance = 0.02;
  EXPECT_EQ(firstAffectedStage(base, c), EdgeStage::Planes);
  c = base;
  c.corners.max_distance = 0.02;
  EXPECT_EQ(firstAffectedStage(base, c), EdgeStage::Corners);

  const SeamParams s;
  SeamParams t = s;
  EXPECT_EQ(firstAffectedSeamStage(s, t), SeamStage::None);
  t.points = 50;
  EXPECT_EQ(firstAffectedSeamStage(s, t), SeamStage::Frames);
  t.hue = {150, 170};
  EXPECT_EQ(firstAffectedSeamStage(s, t), SeamStage::Mask);
}

TEST(Config, ChoicesHaveNameTables) {
  EXPECT_STREQ(enumName(AdjacencyMethod::All), "all");
  EXPECT_EQ(parseEnum<SensorKind>("d435"), SensorKind::D435);
  EXPECT_FALSE(parseEnum<ColorSpace>("lab").has_value());
  EXPECT_EQ(enumChoices<MarkerColour>(), "red, green, blue or gold");
  EXPECT_EQ(findParam("seam.color_space")->choices, (std::vector<std::string>{"hsv", "rgb"}));
}

}  // namespace
}  // namespace seamline
