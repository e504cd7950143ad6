#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/lines_file.h"

namespace seamline {
namespace {

TEST(LinesFile, RoundTrip) {
  LinesFile f;
  f.frame = "robot";
  LineRecord r;
  r.p0 = {0.1871, -0.6524, 0.17};
  r.p1 = {0.2215, -0.5936, 0.1435};
  r.has_extra = true;
  r.id = 3;
  r.normal0 = {0, 0, 1};
  r.normal1 = {0, 1, 0};
  r.concave = true;
  f.lines.push_back(r);
  const std::string path = ::testing::TempDir() + "/lines.txt";
  writeLinesFile(f, path);
  const LinesFile g = readLinesFile(path);
  EXPECT_EQ(g.frame, "robot");
  ASSERT_EQ(g.lines.size(), 1u);
  EXPECT_TRUE(g.lines[0].p0.isApprox(r.p0, 1e-9));
  EXPECT_TRUE(g.lines[0].p1.isApprox(r.p1, 1e-9));
  EXPECT_EQ(g.lines[0].id, 3);
  EXPECT_TRUE(g.lines[0].concave);
  EXPECT_TRUE(g.lines[0].normal1.isApprox(r.normal1));
}

// The operator's names go on a comment line before their row: the numbers stay
// as they were for readers that skip comments, and ours reads the name back.
TEST(LinesFile, NamesAreCommentLinesBeforeTheirRow) {
  LinesFile f;
  LineRecord a, b;
  a.p1 = {1, 0, 0};
  a.name = "root, left\nside";
  b.p1 = {0, 1, 0};
  f.lines = {a, b};
  const std::string text = formatLinesFile(f);
  EXPECT_NE(text.find("\n# name: root, left side\n0.000000 "), std::string::npos) << text;
  const LinesFile g = parseLinesFile(text, "t");
  ASSERT_EQ(g.lines.size(), 2u);
  EXPECT_EQ(g.lines[0].name, "root, left side");
  EXPECT_EQ(g.lines[1].name, "") << "a name belongs to the one row after it";
}

// The engine's joint and fit-up go on a comment row before the name's: the
// name is still read back, the comment is not.
TEST(LinesFile, EngineCommentsGoBeforeTheName) {
  LinesFile f;
  LineRecord a;
  a.p1 = {1, 0, 0};
  a.comment = "seam 0: butt, gap 2.0 mm";
  a.name = "root";
  f.lines = {a};
  const std::string text = formatLinesFile(f);
  EXPECT_NE(text.find("\n# seam 0: butt, gap 2.0 mm\n# name: root\n0.000000 "), std::string::npos) << text;
  const LinesFile g = parseLinesFile(text, "t");
  ASSERT_EQ(g.lines.size(), 1u);
  EXPECT_EQ(g.lines[0].name, "root");
  EXPECT_EQ(g.lines[0].comment, "");
}

TEST(LinesFile, FormatStartsWithVersionAndFrame) {
  LinesFile f;
  const std::string text = formatLinesFile(f);
  EXPECT_EQ(text.rfind("# seamline lines v1\n# frame: sensor\n# columns: x0 y0 z0 x1 y1 z1", 0), 0u);
}

TEST(LinesFile, ReadsPlainSixColumnRowsAndRejectsBadOnes) {
  const auto g = parseLinesFile("# seamline lines v1\n# frame: sensor\n0 0 0 1 1 1\n", "t");
  ASSERT_EQ(g.lines.size(), 1u);
  EXPECT_FALSE(g.lines[0].has_extra);
  EXPECT_THROW(parseLinesFile("0 0 0 1 1 1\n", "t"), Error);
  EXPECT_THROW(parseLinesFile("# seamline lines v1\n0 0 0 1 1\n", "t"), Error);
  EXPECT_THROW(parseLinesFile("# seamline lines v1\n0 0 0 1 x 1\n", "t"), Error);
}

TEST(LinesFile, AnotherVersionIsRefusedEvenWhenItStartsWithV1) {
  EXPECT_EQ(parseLinesFile("# seamline lines v1 \n0 0 0 1 1 1\n", "t").lines.size(), 1u);
  EXPECT_EQ(parseLinesFile("# seamline lines v1\r\n0 0 0 1 1 1\n", "t").lines.size(), 1u);
  for (const char* head : {"# seamline lines v10", "# seamline lines v1.1", "# seamline lines v1x"}) {
    SCOPED_TRACE(head);
    EXPECT_THROW(parseLinesFile(std::string(head) + "\n0 0 0 1 1 1\n", "t"), Error);
  }
}

TEST(LinesFile, TheIdMustBeAWholeNumberWithinInt) {
  const std::string head = "# seamline lines v1\n0 0 0 1 0 0 ";
  const std::string tail = " 0 0 1 1 0 0 1 1\n";
  EXPECT_EQ(parseLinesFile(head + "7" + tail, "t").lines.at(0).id, 7);
  EXPECT_EQ(parseLinesFile(head + "-1" + tail, "t").lines.at(0).id, -1);
  // A cast of these to int was undefined (in practice INT_MIN); now each is an error naming it.
  for (const char* id : {"1e300", "nan", "inf", "2.5", "3000000000", "-2147483649"}) {
    SCOPED_TRACE(id);
    try {
      parseLinesFile(head + id + tail, "t");
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("line 2: the id '" + std::string(id) + "' is not a whole number"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace seamline
