#include <gtest/gtest.h>

#include "core/config.h"
#include "core/errors.h"

namespace seamline {
namespace {

TEST(Config, DefaultYamlEqualsBuiltInDefaults) {
  std::vector<std::string> warnings;
  const Config file = loadConfigFile(std::string(SEAMLINE_SOURCE_DIR) + "/config/default.yaml", Config{}, &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  // Load it over deliberately different values: every key must be present in the file.
  Config odd;
  odd.edges.planes.voxel_size = 1;
  odd.edges.planes.distance_threshold = 1;
  odd.edges.merge.max_distance = 1;
  odd.edges.adjacency.kf = 9;
  odd.edges.lines.min_length = 9;
  odd.edges.corners.max_distance = 9;
  odd.sim.distance = 9;
  const Config over = loadConfigFile(std::string(SEAMLINE_SOURCE_DIR) + "/config/default.yaml", odd, nullptr);
  const Config def;
  EXPECT_EQ(over.edges.planes.voxel_size, def.edges.planes.voxel_size);
  EXPECT_EQ(over.edges.planes.distance_threshold, def.edges.planes.distance_threshold);
  EXPECT_EQ(over.edges.merge.max_distance, def.edges.merge.max_distance);
  EXPECT_EQ(over.edges.adjacency.kf, def.edges.adjacency.kf);
  EXPECT_EQ(over.edges.lines.min_length, def.edges.lines.min_length);
  EXPECT_EQ(over.edges.corners.max_distance, def.edges.corners.max_distance);
  EXPECT_EQ(over.sim.distance, def.sim.distance);
  EXPECT_EQ(file.edges.planes.hypotheses, def.edges.planes.hypotheses);
  EXPECT_EQ(file.edges.planes.seed, def.edges.planes.seed);
  EXPECT_EQ(file.edges.adjacency.method, def.edges.adjacency.method);
  EXPECT_EQ(file.edges.passthrough.x.min, def.edges.passthrough.x.min);
  EXPECT_EQ(file.edges.passthrough.max_range, def.edges.passthrough.max_range);
}

TEST(Config, OverridesAndWarnsOnUnknownKeys) {
  std::vector<std::string> warnings;
  const Config c = parseConfigText("planes:\n  voxel_size: 0.008\n  colour: red\nbogus: 1\n", "t.yaml", Config{}, &warnings);
  EXPECT_DOUBLE_EQ(c.edges.planes.voxel_size, 0.008);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("planes.colour"), std::string::npos);
}

TEST(Config, WrongTypesNameTheKey) {
  try {
    parseConfigText("planes:\n  voxel_size: fine\n", "t.yaml", Config{}, nullptr);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("planes.voxel_size"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseConfigText("passthrough:\n  x: 3\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("planes:\n  hypotheses: 2.5\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("merge:\n  enabled: perhaps\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("[1, 2]", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("planes: {voxel_size: 0.1", "t", Config{}, nullptr), Error);
}

TEST(Config, InvertedOrImpossibleValuesAreErrors) {
  try {
    parseConfigText("passthrough:\n  z: [1.0, 0.5]\n", "t", Config{}, nullptr);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("passthrough.z"), std::string::npos);
  }
  EXPECT_THROW(parseConfigText("planes:\n  voxel_size: -1\n", "t", Config{}, nullptr), Error);
  EXPECT_THROW(parseConfigText("adjacency:\n  method: guess\n", "t", Config{}, nullptr), Error);
  const Config inf = parseConfigText("passthrough:\n  x: [-.inf, 0.5]\n", "t", Config{}, nullptr);
  EXPECT_TRUE(std::isinf(inf.edges.passthrough.x.min));
}

}  // namespace
}  // namespace seamline
