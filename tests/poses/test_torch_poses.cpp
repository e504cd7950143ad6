// Torch poses (issue 12): frames from the joint's planes, the work and travel
// angles against analytic expectations, sampling, approach/retreat, calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"
#include "poses/rotations.h"
#include "poses/torch_poses.h"
#include "seam/seam_pipeline.h"

namespace {

using namespace seamline;
using poses::PoseKind;
using V = Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

double angleDeg(const V& a, const V& b) { return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg; }

// A joint along +x whose face 0 runs from the seam along u0 = +y with its
// free-space normal n0 = +z, and whose face 1 opens `opening_deg` from face 0:
// u1 = (0, cos a, sin a), n1 = (0, sin a, -cos a). 90 deg is the T joint.
struct Joint {
  V u0, u1, n0, n1;
};

Joint joint(double opening_deg) {
  const double a = opening_deg * kDeg;
  return {V(0, 1, 0), V(0, std::cos(a), std::sin(a)), V(0, 0, 1), V(0, std::sin(a), -std::cos(a))};
}

LineRecord line(const V& p0, const V& p1, const V& n0, const V& n1, int id = 0, bool concave = true) {
  LineRecord l;
  l.p0 = p0;
  l.p1 = p1;
  l.has_extra = true;
  l.id = id;
  l.normal0 = n0;
  l.normal1 = n1;
  l.concave = concave;
  return l;
}

LinesFile linesOf(std::vector<LineRecord> lines, const std::string& frame = "sensor") {
  LinesFile f;
  f.frame = frame;
  f.lines = std::move(lines);
  return f;
}

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

const poses::Pose& firstWeld(const poses::SeamPoses& s) { return s.poses[1]; }

// The torch body (from the joint out to the torch) seen in the joint's cross-section.
V bodyInSection(const Eigen::Matrix3d& frame, const V& seam) {
  V body = -frame.col(2);
  body -= body.dot(seam) * seam;
  return body.normalized();
}

template <typename F> void expectError(F&& f, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing '" << words << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(TorchPoses, TJointFrameIsTheBisectorAlongTheLine) {
  const Joint j = joint(90);
  const V p0(-0.12, 0.005, 0.01), p1(0.12, 0.005, 0.01);
  const poses::PoseSet set = poses::posesForLines(linesOf({line(p0, p1, j.n0, j.n1, 7)}), {});
  ASSERT_EQ(set.seams.size(), 1u);
  EXPECT_EQ(set.seams[0].id, 7);
  EXPECT_EQ(set.frame, "sensor");
  for (const poses::Pose& p : set.seams[0].poses) {
    const Eigen::Matrix3d R = p.frame();
    EXPECT_LT(angleDeg(R.col(2), -(j.n0 + j.n1).normalized()), 0.01);
    EXPECT_LT(angleDeg(R.col(2), V(0, -1, -1).normalized()), 0.01) << "the T joint's bisector, written out";
    EXPECT_LT(angleDeg(R.col(0), V::UnitX()), 0.01);
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((R.col(2).cross(R.col(0)) - R.col(1)).norm(), 1e-12) << "y = z x x";
    EXPECT_GE(p.orientation.w(), 0.0);
  }
}

TEST(TorchPoses, BisectorAndAxesForAnyJointOrientationAndOpening) {
  std::mt19937 rng(12);
  for (double opening : {45.0, 60.0, 90.0, 120.0, 150.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Joint j = joint(opening);
      const Eigen::Matrix3d Q = randomRotation(rng);
      const V shift(0.3 * trial, -0.1, 0.7);
      const V p0 = Q * V(-0.1, 0, 0) + shift, p1 = Q * V(0.15, 0, 0) + shift;
      const poses::PoseSet set = poses::posesForLines(linesOf({line(p0, p1, Q * j.n0, Q * j.n1)}), {});
      const Eigen::Matrix3d R = firstWeld(set.seams[0]).frame();
      EXPECT_LT(angleDeg(R.col(2), -(Q * (j.n0 + j.n1)).normalized()), 0.01) << opening;
      EXPECT_LT(angleDeg(R.col(0), (p1 - p0).normalized()), 0.01) << opening;
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    }
  }
}

TEST(TorchPoses, WorkAngleTiltsTheTorchTowardPlaneZero) {
  for (double opening : {60.0, 90.0, 135.0}) {
    const Joint j = joint(opening);
    for (double w : {-25.0, -10.0, 0.0, 5.0, 10.0, 25.0}) {
      for (bool reversed : {false, true}) {
        const V a(-0.1, 0, 0), b(0.1, 0, 0);
        poses::PoseOptions o;
        o.work_angle_deg = w;
        const auto set = poses::posesForLines(linesOf({reversed ? line(b, a, j.n0, j.n1) : line(a, b, j.n0, j.n1)}), o);
        const Eigen::Matrix3d R = firstWeld(set.seams[0]).frame();
        const V body = bodyInSection(R, V::UnitX());
        // Analytic: the body sits opening/2 - w from face 0 and opening/2 + w from face 1.
        EXPECT_NEAR(angleDeg(body, j.u0), opening / 2 - w, 1e-9) << opening << " " << w << " " << reversed;
        EXPECT_NEAR(angleDeg(body, j.u1), opening / 2 + w, 1e-9) << opening << " " << w << " " << reversed;
        EXPECT_NEAR(R.col(2).dot(V::UnitX()), 0.0, 1e-12) << "no travel angle: z stays across the seam";
        EXPECT_LT(angleDeg(R.col(0), reversed ? V(-1, 0, 0) : V(1, 0, 0)), 1e-9);
      }
    }
  }
  // Swapping the planes swaps the side the torch leans to.
  const Joint j = joint(90);
  poses::PoseOptions o;
  o.work_angle_deg = 15;
  const auto swapped = poses::posesForLines(linesOf({line(V(0, 0, 0), V(0.2, 0, 0), j.n1, j.n0)}), o);
  EXPECT_NEAR(angleDeg(bodyInSection(firstWeld(swapped.seams[0]).frame(), V::UnitX()), j.u1), 30.0, 1e-9);
}

TEST(TorchPoses, TravelAnglePushesTowardTheTravelDirection) {
  const Joint j = joint(90);
  const V a(0, 0, 0), b(0.2, 0, 0);
  for (double w : {0.0, 12.0}) {
    for (double t : {-20.0, -5.0, 5.0, 20.0}) {
      poses::PoseOptions o;
      o.work_angle_deg = w;
      o.travel_angle_deg = t;
      const auto set = poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}), o);
      const Eigen::Matrix3d R = firstWeld(set.seams[0]).frame();
      const V x(1, 0, 0);
      // z leans by t toward the travel direction: z . x = sin t (positive: push).
      EXPECT_NEAR(R.col(2).dot(x), std::sin(t * kDeg), 1e-12) << w << " " << t;
      // The work angle is unchanged in the cross-section.
      EXPECT_NEAR(angleDeg(bodyInSection(R, x), j.u0), 45 - w, 1e-9) << w << " " << t;
      // Tool x is the travel direction made orthogonal to z; y stays across the seam.
      const V xExpected = (x - x.dot(R.col(2)) * R.col(2)).normalized();
      EXPECT_LT((R.col(0) - xExpected).norm(), 1e-12);
      EXPECT_NEAR(R.col(1).dot(x), 0.0, 1e-12);
      // The closed form: z = R0 (sin t, -s sin w cos t, cos w cos t), R0 the zero-angle frame.
      const auto base = poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}), {});
      const Eigen::Matrix3d R0 = firstWeld(base.seams[0]).frame();
      const double s = R0.col(1).dot(j.n0) > 0 ? -1 : 1;
      const V zLocal(std::sin(t * kDeg), -s * std::sin(w * kDeg) * std::cos(t * kDeg),
                     std::cos(w * kDeg) * std::cos(t * kDeg));
      EXPECT_LT((R.col(2) - R0 * zLocal).norm(), 1e-12);
    }
  }
  // Push means the torch body trails: the approach pose lies behind the seam start.
  poses::PoseOptions o;
  o.travel_angle_deg = 15;
  const auto set = poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}), o);
  EXPECT_LT(set.seams[0].poses.front().position.x(), a.x());
}

TEST(TorchPoses, SamplingEveryStepWithBothEnds) {
  struct Case {
    double length, step;
    std::size_t welds;
  };
  for (const Case c : {Case{0.24, 0.01, 25}, Case{0.235, 0.01, 25}, Case{0.24, 0.05, 6}, Case{0.03, 1.0, 2}}) {
    poses::PoseOptions o;
    o.step = c.step;
    const V p0(0.1, 0.2, 0.3), p1 = p0 + c.length * V(0, 0.6, 0.8);
    const V n0 = V(0, 0.8, -0.6), n1 = V(1, 0, 0);
    const auto set = poses::posesForLines(linesOf({line(p0, p1, n0, n1)}), o);
    const auto& ps = set.seams[0].poses;
    ASSERT_EQ(ps.size(), c.welds + 2) << c.length << " " << c.step;
    EXPECT_EQ(ps.front().kind, PoseKind::approach);
    EXPECT_EQ(ps.back().kind, PoseKind::retreat);
    for (std::size_t i = 1; i + 1 < ps.size(); ++i) EXPECT_EQ(ps[i].kind, PoseKind::weld);
    EXPECT_LT((ps[1].position - p0).norm(), 1e-15);
    EXPECT_LT((ps[ps.size() - 2].position - p1).norm(), 1e-15);
    const double spacing = c.length / static_cast<double>(c.welds - 1);
    EXPECT_LE(spacing, c.step + 1e-12);
    for (std::size_t i = 2; i + 1 < ps.size(); ++i)
      EXPECT_NEAR((ps[i].position - ps[i - 1].position).norm(), spacing, 1e-12);
    EXPECT_NEAR(set.seams[0].length, c.length, 1e-12);
  }
}

TEST(TorchPoses, ApproachAndRetreatAtStandoffBackAlongToolZ) {
  const Joint j = joint(90);
  for (double standoff : {0.05, 0.02}) {
    poses::PoseOptions o;
    o.standoff = standoff;
    o.travel_angle_deg = 10;
    const auto set = poses::posesForLines(linesOf({line(V(0, 0, 0), V(0.2, 0, 0), j.n0, j.n1)}), o);
    const auto& ps = set.seams[0].poses;
    const poses::Pose &approach = ps.front(), &first = ps[1], &last = ps[ps.size() - 2], &retreat = ps.back();
    EXPECT_LT((approach.position - (first.position - standoff * first.frame().col(2))).norm(), 1e-15);
    EXPECT_LT((retreat.position - (last.position - standoff * last.frame().col(2))).norm(), 1e-15);
    EXPECT_TRUE(approach.orientation.isApprox(first.orientation, 1e-15));
    EXPECT_TRUE(retreat.orientation.isApprox(last.orientation, 1e-15));
    EXPECT_GT((approach.position - first.position).dot(j.n0 + j.n1), 0) << "the approach is on the free side";
  }
}

TEST(TorchPoses, BadLinesAreErrorsThatSayWhy) {
  const Joint j = joint(90);
  const V a(0, 0, 0), b(0.2, 0, 0);
  LineRecord bare;
  bare.p0 = a;
  bare.p1 = b;
  expectError([&] { poses::posesForLines(linesOf({bare}), {}); }, "no plane normals");
  expectError([&] { poses::posesForLines(linesOf({line(a, b, j.n0, j.n1), bare}), {}); }, "row 2 has no plane normals");
  expectError([&] { poses::posesForLines(linesOf({}), {}); }, "no lines");
  expectError([&] { poses::posesForLines(linesOf({line(a, a, j.n0, j.n1, 4)}), {}); },
              "row 1 (id 4): the line has zero length");
  expectError([&] { poses::posesForLines(linesOf({line(a, V(NAN, 0, 0), j.n0, j.n1)}), {}); }, "not a number");
  expectError([&] { poses::posesForLines(linesOf({line(a, b, V(0, NAN, 1), j.n1)}), {}); }, "not a number");
  expectError([&] { poses::posesForLines(linesOf({line(a, b, V::Zero(), j.n1)}), {}); }, "normal is zero");
  expectError([&] { poses::posesForLines(linesOf({line(a, b, j.n0, -j.n0)}), {}); }, "opposite ways");
  expectError([&] { poses::posesForLines(linesOf({line(a, V(0.2, 0, 0.05), j.n0, j.n1)}), {}); },
              "belongs to another line");
  expectError(
      [&] {
        poses::posesForLines(linesOf({line(a, b, j.n0, j.n1, 2), line(a, b, j.n0, j.n1, 2)}), {});
      },
      "two seams have the id 2");
  poses::PoseOptions o;
  o.work_angle_deg = 45;  // the T joint allows up to 45 deg either way, exclusive
  expectError([&] { poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}), o); }, "past plane 0");
  o.work_angle_deg = -50;
  expectError([&] { poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}), o); }, "past plane 1");
  o.work_angle_deg = 44.9;
  EXPECT_NO_THROW(poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}), o));
  const SimilarityTransform identity;
  expectError([&] { poses::posesForLines(linesOf({line(a, b, j.n0, j.n1)}, "robot"), {}, &identity); },
              "already in the robot frame");
}

TEST(TorchPoses, OptionsAreChecked) {
  const Joint j = joint(90);
  const LinesFile f = linesOf({line(V(0, 0, 0), V(0.2, 0, 0), j.n0, j.n1)});
  for (double step : {0.0, -0.01, double(NAN)}) {
    poses::PoseOptions o;
    o.step = step;
    expectError([&] { poses::posesForLines(f, o); }, "step must be a positive distance");
  }
  poses::PoseOptions o;
  o.step = 1e-9;
  expectError([&] { poses::posesForLines(f, o); }, "the step is in metres");
  o = {};
  o.standoff = 0;
  expectError([&] { poses::posesForLines(f, o); }, "standoff");
  o = {};
  o.travel_angle_deg = 90;
  expectError([&] { poses::posesForLines(f, o); }, "travel angle");
  o = {};
  o.work_angle_deg = INFINITY;
  expectError([&] { poses::posesForLines(f, o); }, "work angle");
}

TEST(TorchPoses, ConvexEdgesGiveAWarning) {
  const Joint j = joint(90);
  const auto set = poses::posesForLines(linesOf({line(V(0, 0, 0), V(0.2, 0, 0), j.n0, j.n1, 0, true),
                                                 line(V(0, 0, 0), V(0, 0.2, 0), V(0, 0, 1), V(-1, 0, 0), 1, false)}),
                                        {});
  ASSERT_EQ(set.warnings.size(), 1u);
  EXPECT_NE(set.warnings[0].find("row 2 (id 1) is a convex edge"), std::string::npos) << set.warnings[0];
}

std::vector<OrientedPoint> flatPath(const V& from, const V& to, int rows) {
  std::vector<OrientedPoint> out;
  for (int i = 0; i < rows; ++i) {
    const double u = static_cast<double>(i) / (rows - 1);
    out.push_back({from + u * (to - from), (to - from).normalized(), V::UnitZ()});
  }
  return out;
}

TEST(TorchPoses, PathFrameIsMinusNormalAndTangent) {
  const auto set = poses::posesForPaths({{0, flatPath(V(0, 0, 0), V(0.1, 0, 0), 11)}}, "sensor", {});
  ASSERT_EQ(set.seams[0].poses.size(), 11u + 2);
  for (const auto& p : set.seams[0].poses) {
    const Eigen::Matrix3d R = p.frame();
    EXPECT_LT((R.col(2) - V(0, 0, -1)).norm(), 1e-12);
    EXPECT_LT((R.col(0) - V(1, 0, 0)).norm(), 1e-12);
    // The same frame as the seam module's torchQuaternion (w x y z), up to sign.
    OrientedPoint pp;
    pp.position = p.position;
    pp.tangent = V::UnitX();
    pp.normal = V::UnitZ();
    const Eigen::Vector4d q = seam::torchQuaternion(pp);
    const Eigen::Vector4d mine(p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z());
    EXPECT_LT(std::min((q - mine).norm(), (q + mine).norm()), 1e-12);
  }
  // A flat seam along x is a half-turn about x: the case URScript's rotation vector must get right.
  EXPECT_NEAR(poses::rotationVector(set.seams[0].poses[1].orientation).norm(), kPi, 1e-12);
}

TEST(TorchPoses, PathWorkAndTravelAngles) {
  for (double w : {-20.0, 15.0}) {
    for (double t : {0.0, 10.0}) {
      poses::PoseOptions o;
      o.work_angle_deg = w;
      o.travel_angle_deg = t;
      const auto set = poses::posesForPaths({{0, flatPath(V(0, 0, 0), V(0.1, 0, 0), 5)}}, "sensor", o);
      const Eigen::Matrix3d R = set.seams[0].poses[1].frame();
      // Zero-angle frame: x = +X, y = z x x = -Y, z = -Z. A work angle w turns
      // about +x, so the body (-z) swings toward tool y = -Y by w.
      const V body = bodyInSection(R, V::UnitX());
      EXPECT_NEAR(body.dot(V(0, -1, 0)), std::sin(w * kDeg), 1e-12);
      EXPECT_NEAR(body.dot(V(0, 0, 1)), std::cos(w * kDeg), 1e-12);
      EXPECT_NEAR(R.col(2).dot(V::UnitX()), std::sin(t * kDeg), 1e-12);
    }
  }
}

TEST(TorchPoses, CurvedPathSampledByArcLength) {
  // A quarter circle of radius 0.1 m on a horizontal plate, 91 rows.
  std::vector<OrientedPoint> arc;
  for (int i = 0; i <= 90; ++i) {
    const double a = i * kDeg;
    arc.push_back({V(0.1 * std::cos(a), 0.1 * std::sin(a), 0), V(-std::sin(a), std::cos(a), 0), V::UnitZ()});
  }
  poses::PoseOptions o;
  o.step = 0.01;
  const auto set = poses::posesForPaths({{3, arc}}, "sensor", o);
  const auto& ps = set.seams[0].poses;
  const double polyline = 90 * 2 * 0.1 * std::sin(0.5 * kDeg);
  EXPECT_NEAR(set.seams[0].length, polyline, 1e-12);
  const std::size_t welds = static_cast<std::size_t>(std::ceil(polyline / 0.01));
  ASSERT_EQ(ps.size(), welds + 1 + 2);
  EXPECT_LT((ps[1].position - arc.front().position).norm(), 1e-15);
  EXPECT_LT((ps[ps.size() - 2].position - arc.back().position).norm(), 1e-15);
  for (std::size_t i = 1; i + 1 < ps.size(); ++i) {
    const V& p = ps[i].position;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.1, 0.1 * (1 - std::cos(0.5 * kDeg)) + 1e-12) << "on the polyline";
    const Eigen::Matrix3d R = ps[i].frame();
    EXPECT_LT((R.col(2) - V(0, 0, -1)).norm(), 1e-12);
    const V tangent(-p.y(), p.x(), 0);
    // Position and tangent are blended with the same weights between rows 1 deg
    // apart, so x is the circle's tangent at the blended point itself.
    EXPECT_LT(angleDeg(R.col(0), tangent), 1e-6) << "x along the circle's tangent";
  }
}

TEST(TorchPoses, BadPathsAreErrors) {
  const auto ok = flatPath(V(0, 0, 0), V(0.1, 0, 0), 5);
  expectError([&] { poses::posesForPaths({}, "sensor", {}); }, "no path rows");
  expectError([&] { poses::posesForPaths({{2, {ok[0]}}}, "sensor", {}); }, "path 2 has 1 row(s)");
  auto same = ok;
  for (auto& p : same) p.position = V(1, 2, 3);
  expectError([&] { poses::posesForPaths({{0, same}}, "sensor", {}); }, "zero length");
  auto nan = ok;
  nan[2].position.y() = NAN;
  expectError([&] { poses::posesForPaths({{0, nan}}, "sensor", {}); }, "point 3: a coordinate");
  auto along = ok;
  along[1].normal = V::UnitX();
  expectError([&] { poses::posesForPaths({{0, along}}, "sensor", {}); }, "from perpendicular to the tangent");
  auto back = ok;
  for (auto& p : back) p.tangent = -p.tangent;
  expectError([&] { poses::posesForPaths({{0, back}}, "sensor", {}); }, "against the order of the rows");
  expectError([&] { poses::posesForPaths({{1, ok}, {1, ok}}, "sensor", {}); }, "two seams have the id 1");
}

SimilarityTransform someTransform(double scale) {
  SimilarityTransform t;
  t.scale = scale;
  t.rotation = Eigen::AngleAxisd(0.7, V(1, -2, 0.5).normalized()).toRotationMatrix();
  t.translation = V(0.5, -0.2, 0.1);
  return t;
}

TEST(TorchPoses, CalibrationMapsPositionsAndRotatesOrientations) {
  const Joint j = joint(90);
  const LinesFile lines = linesOf({line(V(-0.1, 0.02, 0.8), V(0.13, 0.02, 0.8), j.n0, j.n1, 0)});
  const auto arc = flatPath(V(0, 0, 0.7), V(0.1, 0.05, 0.7), 9);
  poses::PoseOptions o;
  o.work_angle_deg = 10;
  o.travel_angle_deg = -7;
  const SimilarityTransform T = someTransform(1.0);
  for (bool isPath : {false, true}) {
    const auto sensor = isPath ? poses::posesForPaths({{0, arc}}, "sensor", o) : poses::posesForLines(lines, o);
    const auto robot = isPath ? poses::posesForPaths({{0, arc}}, "sensor", o, &T) : poses::posesForLines(lines, o, &T);
    EXPECT_EQ(robot.frame, "robot");
    ASSERT_EQ(sensor.seams[0].poses.size(), robot.seams[0].poses.size());
    for (std::size_t i = 0; i < sensor.seams[0].poses.size(); ++i) {
      const auto &s = sensor.seams[0].poses[i], &r = robot.seams[0].poses[i];
      EXPECT_LT((r.position - T.apply(s.position)).norm(), 1e-12) << i;
      EXPECT_LT((r.frame() - T.rotation * s.frame()).norm(), 1e-12) << i;
    }
  }
  // A scale maps the seam's points, not the torch: orientations still follow the
  // rotation alone and the standoff stays what was asked, in robot metres.
  const SimilarityTransform S = someTransform(1.25);
  const auto sensor = poses::posesForLines(lines, o);
  const auto robot = poses::posesForLines(lines, o, &S);
  const auto &sp = sensor.seams[0].poses, &rp = robot.seams[0].poses;
  EXPECT_LT((rp[1].position - S.apply(lines.lines[0].p0)).norm(), 1e-12);
  EXPECT_LT((rp[rp.size() - 2].position - S.apply(lines.lines[0].p1)).norm(), 1e-12);
  EXPECT_NEAR(robot.seams[0].length, 1.25 * sensor.seams[0].length, 1e-12);
  EXPECT_LT((rp[1].frame() - S.rotation * sp[1].frame()).norm(), 1e-12);
  EXPECT_NEAR((rp[0].position - rp[1].position).norm(), o.standoff, 1e-12);
  EXPECT_EQ(rp.size(), static_cast<std::size_t>(std::ceil(1.25 * 0.23 / o.step - 1e-6)) + 3);
}

TEST(TorchPoses, TorchFrameRejectsParallelAxes) {
  expectError([] { poses::torchFrame(V(1, 0, 0), V(2, 0, 0), 0, 0); }, "along the travel direction");
  expectError([] { poses::torchFrame(V::Zero(), V(0, 0, 1), 0, 0); }, "zero vector");
}

}  // namespace
