// The path v1 and paths v1 readers (the paths file: several curved seams).
#include <gtest/gtest.h>

#include "core/errors.h"
#include "seam/path_file.h"
#include "seam/paths_file.h"

namespace {

using namespace seamline;

template <typename F> void expectError(F&& f, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing '" << words << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

OrientedPoint point(double x, double y, double z) {
  OrientedPoint p;
  p.position = {x, y, z};
  p.tangent = {1, 0, 0};
  p.normal = {0, 0, 1};
  return p;
}

TEST(PathsFile, RoundTripKeepsSeamsFrameAndOrder) {
  seam::PathsFile f;
  f.frame = "robot";
  f.seams.push_back({4, {point(0, 0, 0), point(0.01, 0, 0), point(0.02, 0, 0)}});
  f.seams.push_back({1, {point(0, 0.1, 0), point(0.01, 0.1, 0)}});
  const std::string text = seam::formatPathsFile(f);
  EXPECT_EQ(text.rfind("# seamline paths v1\n# frame: robot\n# columns: id x y z tx ty tz nx ny nz\n", 0), 0u);
  const seam::PathsFile back = seam::parsePathsFile(text, "mem");
  EXPECT_EQ(back.frame, "robot");
  ASSERT_EQ(back.seams.size(), 2u);
  EXPECT_EQ(back.seams[0].id, 4);
  EXPECT_EQ(back.seams[1].id, 1);
  ASSERT_EQ(back.seams[0].points.size(), 3u);
  EXPECT_NEAR(back.seams[0].points[2].position.x(), 0.02, 1e-9);
  EXPECT_NEAR(back.seams[1].points[1].position.y(), 0.1, 1e-9);
  EXPECT_NEAR(back.seams[1].points[1].normal.z(), 1.0, 1e-9);
}

TEST(PathsFile, ReaderErrors) {
  const std::string head = "# seamline paths v1\n# frame: sensor\n";
  const std::string row0 = "0 0 0 0 1 0 0 0 0 1\n", row1 = "1 0 0.1 0 1 0 0 0 0 1\n";
  expectError([&] { seam::parsePathsFile("", "p.txt"); }, "empty");
  expectError([&] { seam::parsePathsFile("# seamline path v1\n0 0 0 1 0 0 0 0 1\n", "p.txt"); },
              "not a seamline paths v1 file");
  expectError([&] { seam::parsePathsFile(head + "0 0 0 1 0 0 0 0 1\n", "p.txt"); },
              "line 3: a paths row needs 10 numbers");
  expectError([&] { seam::parsePathsFile(head + "0.5 0 0 0 1 0 0 0 0 1\n", "p.txt"); }, "whole number");
  expectError([&] { seam::parsePathsFile(head + "0 0 0 zero 1 0 0 0 0 1\n", "p.txt"); }, "'zero' is not a number");
  expectError([&] { seam::parsePathsFile(head + row0 + row1 + row0, "p.txt"); },
              "line 5: the rows of seam 0 are not consecutive");
  EXPECT_EQ(seam::parsePathsFile(head + row0 + row0 + row1, "p.txt").seams.size(), 2u);
  EXPECT_TRUE(seam::parsePathsFile(head, "p.txt").seams.empty());
  EXPECT_EQ(seam::parsePathsFile(head + "  # an indented comment\n" + row0, "p.txt").seams.size(), 1u);
}

TEST(PathFile, ParseKeepsTheFrameAndNamesBadRows) {
  const seam::PathFile f = seam::parsePathFile(
      "# seamline path v1\n# frame: robot\n# columns: x y z tx ty tz nx ny nz\n"
      "0 0 0 1 0 0 0 0 1\n\n0.01 0 0 1 0 0 0 0 1\r\n",
      "p.txt");
  EXPECT_EQ(f.frame, "robot");
  ASSERT_EQ(f.points.size(), 2u);
  EXPECT_NEAR(f.points[1].position.x(), 0.01, 1e-12);
  expectError([] { seam::parsePathFile("# seamline paths v1\n", "p.txt"); }, "not a seamline path v1 file");
  expectError([] { seam::parsePathFile("# seamline path v1\n0 0 0 1 0 0\n", "p.txt"); },
              "line 2: a path row needs 9 numbers");
}

}  // namespace
