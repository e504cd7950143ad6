// The session file's reader alone (as its fuzz target builds it): Qt Core, no
// display. Numbers a session cannot hold are errors that name the key, not a
// cast: json::get<int> on 1e300 is undefined behaviour, and on 4294967297 it
// wraps to 1.
#include <gtest/gtest.h>

#include <string>

#include "app/session_file.h"
#include "core/errors.h"

namespace seamline::app {
namespace {

const QString kPath = QStringLiteral("/tmp/fuzz-free/s.seamline");

std::string session(const std::string& line, const std::string& extra = "") {
  return R"({"version": 1, "clouds": [{"path": "c.pcd", "bytes": 10, "sha256": "ab"}], "lines": [)" + line + "]" +
         extra + "}";
}

std::string line(const std::string& fields) { return R"({"p0": [0, 0, 0], "p1": [1, 0, 0], )" + fields + "}"; }

std::string parseError(const std::string& text) {
  try {
    parseSessionJson(text, kPath);
  } catch (const Error& e) {
    return e.what();
  }
  return "(parsed)";
}

TEST(SessionFile, WholeNumbersAreReadWithinTheirRange) {
  const SessionData d = parseSessionJson(
      session(line(R"("id": 3.0, "planes": [1, 2], "origin": 7)"), R"(, "next_hand_uid": 1000005)"), kPath);
  ASSERT_EQ(d.lines.size(), 1u);
  EXPECT_EQ(d.lines[0].uid, 3);  // a whole floating value, as before
  EXPECT_EQ(d.lines[0].planes[1], 2);
  EXPECT_EQ(d.lines[0].origin, 7);
  EXPECT_EQ(d.next_hand_uid, 1000005);
  EXPECT_EQ(d.clouds.at(0).bytes, 10);
}

TEST(SessionFile, NumbersBeyondTheirTypeAreErrorsNamingTheKey) {
  const std::pair<std::string, std::string> cases[] = {
      {session(line(R"("id": 1e300)")), "lines[0].id must be a whole number"},
      {session(line(R"("id": -1e300)")), "lines[0].id must be a whole number"},
      {session(line(R"("id": 2.5)")), "lines[0].id must be a whole number"},
      {session(line(R"("id": 4294967297)")), "lines[0].id must be a whole number"},
      {session(line(R"("id": 18446744073709551615)")), "lines[0].id must be a whole number"},
      {session(line(R"("id": 1, "planes": [1e20, 0])")), "lines[0].planes[0] must be a whole number"},
      {session(line(R"("id": 1, "origin": -3e9)")), "lines[0].origin must be a whole number"},
      {session(line(R"("id": 1)"), R"(, "next_hand_uid": 1e10)"), "next_hand_uid must be a whole number"},
      {session("", R"(, "paths": [{"id": 1e300, "points": []}])"), "paths[0].id must be a whole number"},
      {session("", R"(, "paths": [{"id": -2147483649, "points": []}])"), "paths[0].id must be a whole number"},
      {R"({"version": 1, "clouds": [{"path": "c.pcd", "bytes": 1e300, "sha256": "ab"}], "lines": []})",
       "clouds[0].bytes must be a whole number"},
      {session("", R"(, "config": {"seam": {"hue": [4294967326, 50]}})"),
       "config key 'seam.hue' must be a whole number"},
      {session("", R"(, "config": {"planes": {"hypotheses": 18446744073709551615}})"),
       "config key 'planes.hypotheses' must be a whole number"},
  };
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    const std::string e = parseError(text);
    EXPECT_NE(e.find("'/tmp/fuzz-free/s.seamline': " + message), std::string::npos) << e;
  }
}

// A field of the wrong type: a message a person reads (what was expected, where),
// not nlohmann's "[json.exception.type_error.304] cannot use at() with number".
TEST(SessionFile, AWronglyTypedFieldSaysWhatWasExpectedAndWhere) {
  const std::string two = line(R"("id": 1)") + ", " + line(R"("id": 2, "kept": "yes")");
  const std::string calibration = R"(, "calibration": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], )"
                                  R"("translation": [0, 0, 0]}, "calibration_path": 3)";
  const std::pair<std::string, std::string> cases[] = {
      {R"({"version": 1, "clouds": [{"path": 3, "bytes": 1, "sha256": "ab"}], "lines": []})",
       "clouds[0].path: expected a string, got a number"},
      {R"({"version": 1, "clouds": [3], "lines": []})",
       "clouds[0]: expected an object with named fields, got a number"},
      {R"({"version": 1, "clouds": [{"bytes": 1, "sha256": "ab"}], "lines": []})",
       "clouds[0]: the field 'path' is missing"},
      {R"({"version": 1, "clouds": 3, "lines": []})", "'clouds' must be a list of clouds"},
      {session("", R"(, "camera": {"position": "here"})"), "camera.position: expected an array, got a string"},
      // These said "in 'lines'" (issue 21), and original_path "in 'camera'".
      {session("", R"(, "detected": "yes")"), "detected: expected a boolean, got a string"},
      {session("", R"(, "deleted": 4)"), "deleted: expected an array, got a number"},
      {session(two), "lines[1].kept: expected a boolean, got a string"},
      {session("", R"(, "deleted": [)" + line(R"("id": 4, "name": 5)") + "]"),
       "deleted[0].name: expected a string, got a number"},
      {session(line(R"("id": 1, "normals": [[0, 0, 1]])")), "lines[0].normals: expected 2 values, got 1"},
      {session("", R"(, "original_path": 3)"), "original_path: expected a string, got a number"},
      {session("", calibration), "calibration_path: expected a string, got a number"},
      {session("", R"(, "paths": [{"id": 0, "name": 7, "points": []}])"),
       "paths[0].name: expected a string, got a number"},
      {R"({"version": 1, "clouds": [], "lines": 4})", "lines: expected an array, got a number"},
      {session("", R"(, "config": 3)"), "config: expected an object, got a number"},
  };
  for (const auto& [text, message] : cases) {
    SCOPED_TRACE(text);
    const std::string e = parseError(text);
    EXPECT_NE(e.find(message), std::string::npos) << e;
    EXPECT_NE(e.find("not a valid Seamline session"), std::string::npos) << e;
    EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
  }
}

// A millimetre cloud opened in metres keeps its scale (issue 21): written and read
// back; a session of an older version (no "scale") has its clouds at 1.
TEST(SessionFile, ACloudsScaleRoundTripsAndIsOneWhenAbsent) {
  SessionData d = parseSessionJson(session(""), kPath);
  ASSERT_EQ(d.clouds.size(), 1u);
  EXPECT_EQ(d.clouds[0].scale, 1.0);
  d.clouds[0].scale = 0.001;
  EXPECT_EQ(parseSessionJson(formatSessionJson(d, kPath), kPath).clouds.at(0).scale, 0.001);
  for (const char* bad : {"0", "-0.001", "\"small\""})
    EXPECT_NE(
        parseError(std::string(R"({"version": 1, "clouds": [{"path": "c.pcd", "bytes": 1, "sha256": "ab", "scale": )") +
                   bad + "}], \"lines\": []}")
            .find("scale must be a number"),
        std::string::npos)
        << bad;
}

TEST(SessionFile, AVersionBeyondIntIsNotVersionOne) {
  // get<int> read 4294967297 as 1 and took the file for a version 1 session.
  EXPECT_NE(parseError(session("", "").replace(12, 1, "4294967297")).find("is a session of version 4294967297"),
            std::string::npos);
  EXPECT_EQ(parseError(session("")), "(parsed)");
}

// The Poses panel's settings (issue 24): written and read back exactly; a session
// of an older version (no "weld") opens with the defaults; a value the engine
// refuses is an error that says where.
TEST(SessionFile, WeldSettingsRoundTripAndOldSessionsOpen) {
  SessionData d = parseSessionJson(session(""), kPath);
  EXPECT_TRUE(d.weld == WeldSettings{});
  d.weld.defaults.work_angle_deg = 12.5;
  d.weld.defaults.retreat_standoff = 0.075;
  d.weld.seams[7] = poses::SeamSettings{d.weld.defaults, true};
  d.weld.seams[7].pose.step = 0.0125;
  d.weld.seams[1000002].pose.travel_angle_deg = -3;
  d.weld.program.tool = "tTorch2";
  d.weld.program.wobj = "wobjTable";
  d.weld.program.weld_speed = 0.0123;
  d.weld.program.blend = 0;
  const SessionData back = parseSessionJson(formatSessionJson(d, kPath), kPath);
  EXPECT_TRUE(back.weld == d.weld);
  EXPECT_EQ(back.weld.seams.at(7).reverse, true);

  EXPECT_NE(parseError(session("", R"(, "weld": {"defaults": {"step": -1}})")).find("weld defaults: step must be"),
            std::string::npos);
  EXPECT_NE(parseError(session("", R"(, "weld": {"program": {"tool": "1 bad"}})")).find("not a RAPID identifier"),
            std::string::npos);
  EXPECT_NE(parseError(session("", R"(, "weld": {"seams": [{"step": 0.01}]})")).find("'line'"), std::string::npos);
}

// The path seams: a curve's kind, a dropped path's flag and a path's own weld
// settings (under 'path') come back; a kind that does not fit the id, a path of
// one sample, two paths with one id and a weld seam naming both are refused.
TEST(SessionFile, PathSeamsRoundTripWithKindKeptAndWeldSettings) {
  SessionData d = parseSessionJson(session(""), kPath);
  const std::vector<OrientedPoint> two{{{0, 0, 1}, {1, 0, 0}, {0, 0, -1}}, {{0.1, 0, 1}, {1, 0, 0}, {0, 0, -1}}};
  OrientedPath colour(0, two), curve(1000, two);
  colour.kept = false;
  curve.kind = "ellipse";
  d.paths = {colour, curve};
  d.weld.seams[2001000] = poses::SeamSettings{d.weld.defaults, true};
  const std::string text = formatSessionJson(d, kPath);
  EXPECT_NE(text.find("\"path\": 1000"), std::string::npos);
  const SessionData back = parseSessionJson(text, kPath);
  ASSERT_EQ(back.paths.size(), 2u);
  EXPECT_TRUE(back.paths[0] == colour);
  EXPECT_TRUE(back.paths[1] == curve);
  EXPECT_TRUE(back.weld == d.weld);

  const std::string pts = R"("points": [[0,0,1,1,0,0,0,0,-1],[0.1,0,1,1,0,0,0,0,-1]])";
  const auto paths = [](const std::string& list) { return session("", ", \"paths\": [" + list + "]"); };
  EXPECT_NE(parseError(paths(R"({"id": 3, "kind": "circle", )" + pts + "}")).find("colour path's id"),
            std::string::npos);
  EXPECT_NE(parseError(paths(R"({"id": 1001, )" + pts + "}")).find("curve's id"), std::string::npos);
  EXPECT_NE(parseError(paths(R"({"id": 1001, "kind": "spiral", )" + pts + "}")).find("not a kind of path"),
            std::string::npos);
  EXPECT_NE(parseError(paths(R"({"id": 0, "points": [[0,0,1,1,0,0,0,0,-1]]})")).find("at least 2 samples"),
            std::string::npos);
  EXPECT_NE(parseError(paths(R"({"id": 0, )" + pts + R"(}, {"id": 0, )" + pts + "}")).find("earlier path"),
            std::string::npos);
  EXPECT_NE(parseError(paths(R"({"id": 0, "kept": 1, )" + pts + "}")).find("paths[0].kept"), std::string::npos);
  EXPECT_NE(parseError(paths(R"({"id": 0, "points": [[0,0,1,1,0,0,0,0,0],[0.1,0,1,1,0,0,0,0,-1]]})"))
                .find("tangent or normal is zero"),
            std::string::npos);
  EXPECT_NE(
      parseError(paths(R"({"id": 0, "points": [[0,0,1,1,0,0,0,0,-1],[0,0,1,1,0,0,0,0,-1]]})")).find("at one point"),
      std::string::npos);
  EXPECT_NE(parseError(session("", R"(, "weld": {"seams": [{"line": 1, "path": 1}]})")).find("names a line and a path"),
            std::string::npos);
}

}  // namespace
}  // namespace seamline::app
