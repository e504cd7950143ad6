#include "calib/hand_eye.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calib/hand_eye_solvers.h"
#include "calib/pose_math.h"
#include "core/angles.h"
#include "core/errors.h"

namespace seamline::calib {

namespace {

// Below this rotation about a second axis the rotation about the first is not
// determined (a good robot's and target's noise is 0.01 to 0.1 deg).
constexpr double kMinSecondAxisDeg = 2.0;
constexpr double kWeakSecondAxisDeg = 10.0;
constexpr double kMinRotationDeg = 2.0;
constexpr double kWeakRotationDeg = 15.0;

const HandEyeMethod kClosedForms[] = {HandEyeMethod::Tsai, HandEyeMethod::Park, HandEyeMethod::Horaud,
                                      HandEyeMethod::Andreff, HandEyeMethod::Daniilidis};

std::string fmt(const char* format, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

void checkFinite(const std::vector<PosePair>& pairs) {
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    if (!p.flange.matrix().allFinite() || !p.target.matrix().allFinite())
      throw Error("hand-eye pose pair " + std::to_string(i + 1) + " has a number that is not finite");
    for (const Eigen::Isometry3d* t : {&p.flange, &p.target}) {
      const Eigen::Matrix3d& R = t->linear();
      if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
        throw Error("hand-eye pose pair " + std::to_string(i + 1) + " has a rotation that is not a rotation");
    }
    for (const Eigen::Isometry3d* t : {&p.flange, &p.target})
      if (t->translation().norm() > 20)
        throw Error("hand-eye pose pair " + std::to_string(i + 1) + " has a translation of " +
                    fmt("%.4g", t->translation().norm()) +
                    ": poses are in metres (a reading in millimetres must be divided by 1000)");
  }
}

struct MotionSpread {
  double largest_deg = 0, second_axis_deg = 0;
};

// The flange's rotations between every two poses, as rotation vectors in its
// own frame: AX = XB needs rotations about at least two different axes. The
// main axis is the dominant direction of those vectors; the second number is
// the largest rotation across it (0 when every motion turns about one axis).
MotionSpread motionSpread(const std::vector<PosePair>& pairs) {
  std::vector<Eigen::Vector3d> motions;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  MotionSpread s;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    for (std::size_t j = i + 1; j < pairs.size(); ++j) {
      motions.push_back(rotationLog(pairs[i].flange.linear().transpose() * pairs[j].flange.linear()));
      s.largest_deg = std::max(s.largest_deg, motions.back().norm() / kDeg);
      M += motions.back() * motions.back().transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  const Eigen::Vector3d axis = es.eigenvectors().col(2);
  for (const auto& v : motions) s.second_axis_deg = std::max(s.second_axis_deg, (v - v.dot(axis) * axis).norm() / kDeg);
  return s;
}

void checkMotions(const MotionSpread& s, std::vector<std::string>& warnings) {
  if (s.largest_deg < kMinRotationDeg)
    throw Error("hand-eye calibration needs the flange to rotate between the poses; the largest rotation is " +
                fmt("%.2f deg", s.largest_deg) + ": turn it by 30 deg or more about at least two different axes");
  if (s.second_axis_deg < kMinSecondAxisDeg)
    throw Error(
        "hand-eye calibration needs rotations about at least two different axes; the flange's rotations "
        "between the poses are all about one axis (at most " +
        fmt("%.2f deg", s.second_axis_deg) + " about any other): tilt the flange about a second axis for some poses");
  if (s.second_axis_deg < kWeakSecondAxisDeg)
    warnings.push_back("the flange turns by at most " + fmt("%.1f deg", s.second_axis_deg) +
                       " about a second axis: the rotation about the main one is poorly determined; add poses "
                       "tilted about other axes by 20 deg or more");
  if (s.largest_deg < kWeakRotationDeg)
    warnings.push_back("the largest rotation between two poses is " + fmt("%.1f deg", s.largest_deg) +
                       ": with small rotations the translation is poorly determined; rotate by 30 deg or more");
}

MethodScore scoreOf(const std::string& name, const detail::PoseEquations& eq, const Eigen::Isometry3d& P,
                    const Eigen::Isometry3d& Q) {
  MethodScore s;
  s.method = name;
  double r = 0, t = 0;
  detail::rmsOf(eq, P, Q, r, t);
  s.rms_rotation_deg = r / kDeg;
  s.rms_translation = t;
  return s;
}

struct Candidate {
  Eigen::Isometry3d P, Q;
  MethodScore score;
};

// Every closed form (the five AX = XB ones and the two robot-world ones).
std::vector<Candidate> closedForms(const detail::PoseEquations& eq) {
  std::vector<Candidate> out;
  for (HandEyeMethod m : kClosedForms) {
    Candidate c;
    if (detail::closedForm(m, eq, c.P)) {
      c.Q = detail::targetFor(eq, c.P);
      c.score = scoreOf(methodName(m), eq, c.P, c.Q);
    } else {
      c.score.method = methodName(m);
      c.score.failed = true;
    }
    out.push_back(c);
  }
  for (int which : {0, 1}) {
    Candidate c;
    const char* name = which == 0 ? "shah" : "li";
    if (detail::robotWorld(which, eq, c.P, c.Q)) {
      c.Q = detail::targetFor(eq, c.P);
      c.score = scoreOf(name, eq, c.P, c.Q);
    } else {
      c.score.method = name;
      c.score.failed = true;
    }
    out.push_back(c);
  }
  return out;
}

// The candidate with the lowest sum of its rms errors, each relative to the
// best of its kind (rotation and translation have no common unit).
const Candidate* bestOf(const std::vector<Candidate>& cs) {
  double minR = std::numeric_limits<double>::infinity(), minT = minR;
  for (const auto& c : cs)
    if (!c.score.failed) {
      minR = std::min(minR, c.score.rms_rotation_deg);
      minT = std::min(minT, c.score.rms_translation);
    }
  const Candidate* best = nullptr;
  double bestScore = std::numeric_limits<double>::infinity();
  for (const auto& c : cs) {
    if (c.score.failed) continue;
    const double s = c.score.rms_rotation_deg / std::max(minR, 1e-12) + c.score.rms_translation / std::max(minT, 1e-15);
    if (std::isfinite(s) && s < bestScore) {
      bestScore = s;
      best = &c;
    }
  }
  return best;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void leaveOneOut(const std::vector<PosePair>& pairs, const HandEyeOptions& options, HandEyeResult& r,
                 Progress* progress) {
  const std::size_t n = pairs.size();
  for (std::size_t i = 0; i < n; ++i) {
    reportProgress(progress, 0.2 + 0.8 * double(i) / double(n), "leave-one-out");
    std::vector<PosePair> rest;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) rest.push_back(pairs[j]);
    auto& p = r.poses[i];
    try {
      const HandEyeSolution s = solveHandEye(rest, options);
      const PoseResidual e = poseResidual(pairs[i], s.hand_eye, s.target, options.setup);
      p.leave_one_out_rotation_deg = e.rotation_deg;
      p.leave_one_out_translation = e.translation;
    } catch (const CancelledError&) {
      throw;
    } catch (const Error&) {
      p.leave_one_out_rotation_deg = p.leave_one_out_translation = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

void flagSuspicious(const HandEyeOptions& options, HandEyeResult& r) {
  const std::size_t n = r.poses.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> rot, tr;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && std::isfinite(r.poses[j].leave_one_out_translation)) {
        rot.push_back(r.poses[j].leave_one_out_rotation_deg);
        tr.push_back(r.poses[j].leave_one_out_translation);
      }
    auto& p = r.poses[i];
    if (rot.empty() || !std::isfinite(p.leave_one_out_translation)) continue;
    const double mr = median(rot), mt = median(tr);
    const bool badT = p.leave_one_out_translation > options.suspicious_factor * mt &&
                      p.leave_one_out_translation > options.suspicious_min_translation;
    const bool badR = p.leave_one_out_rotation_deg > options.suspicious_factor * mr &&
                      p.leave_one_out_rotation_deg > options.suspicious_min_rotation_deg;
    if (!badT && !badR) continue;
    p.suspicious = true;
    r.warnings.push_back(
        "pose pair " + std::to_string(i + 1) + " is off by " +
        fmt("%.2f mm and %.3f deg", p.leave_one_out_translation * 1000, p.leave_one_out_rotation_deg) +
        " when predicted from the others (their median: " + fmt("%.2f mm and %.3f deg", mt * 1000, mr) +
        "): check the robot's reading and the target's image, or leave it out");
  }
}

// A closed form chosen by hand whose residuals are far above another's: OpenCV
// 4.6's Tsai, Horaud and Daniilidis break down on some pose sets (motions near
// 180 deg, quaternion signs: opencv/opencv#24871).
void warnIfWorseThanAnother(HandEyeResult& r) {
  if (r.method == HandEyeMethod::Refined) return;
  const MethodScore* best = nullptr;
  for (const auto& c : r.closed_forms)
    if (!c.failed && (!best || c.rms_translation < best->rms_translation)) best = &c;
  if (!best || best->method == methodName(r.method)) return;
  if (r.rms_translation > 3 * best->rms_translation + 1e-4)
    r.warnings.push_back(std::string(methodName(r.method)) + "'s residuals (" +
                         fmt("%.2f mm", r.rms_translation * 1000) + ") are far above " + best->method + "'s (" +
                         fmt("%.2f mm", best->rms_translation * 1000) +
                         "); OpenCV 4.6's closed forms break down on some pose sets: use --method refined");
}

}  // namespace

const char* methodName(HandEyeMethod m) {
  switch (m) {
    case HandEyeMethod::Tsai: return "tsai";
    case HandEyeMethod::Park: return "park";
    case HandEyeMethod::Horaud: return "horaud";
    case HandEyeMethod::Andreff: return "andreff";
    case HandEyeMethod::Daniilidis: return "daniilidis";
    case HandEyeMethod::Refined: return "refined";
  }
  return "refined";
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = {"tsai", "park", "horaud", "andreff", "daniilidis", "refined"};
  return names;
}

HandEyeMethod parseMethod(const std::string& name) {
  for (HandEyeMethod m : {HandEyeMethod::Tsai, HandEyeMethod::Park, HandEyeMethod::Horaud, HandEyeMethod::Andreff,
                          HandEyeMethod::Daniilidis, HandEyeMethod::Refined})
    if (name == methodName(m)) return m;
  throw Error("unknown hand-eye method '" + name +
              "'; the methods are tsai, park, horaud, andreff, daniilidis, refined");
}

const char* setupName(HandEyeSetup s) { return s == HandEyeSetup::EyeInHand ? "eye_in_hand" : "eye_to_hand"; }

PoseResidual poseResidual(const PosePair& pair, const Eigen::Isometry3d& hand_eye, const Eigen::Isometry3d& target,
                          HandEyeSetup setup) {
  const detail::PoseEquations eq = detail::equationsOf({pair}, setup);
  const detail::Residual r = detail::residualOf(eq.G[0], eq.C[0], hand_eye, target);
  PoseResidual p;
  p.rotation_deg = r.rotation.norm() / kDeg;
  p.translation = r.translation.norm();
  return p;
}

HandEyeSolution solveHandEye(const std::vector<PosePair>& pairs, const HandEyeOptions& options) {
  if (pairs.size() < 3)
    throw Error(
        "hand-eye calibration needs at least 3 pose pairs (better 10 to 20) with rotations about two "
        "different axes; got " +
        std::to_string(pairs.size()));
  checkFinite(pairs);
  const detail::PoseEquations eq = detail::equationsOf(pairs, options.setup);
  HandEyeSolution s;
  const std::vector<Candidate> candidates = closedForms(eq);
  for (const auto& c : candidates) s.closed_forms.push_back(c.score);
  const Candidate* start = nullptr;
  if (options.method == HandEyeMethod::Refined) {
    start = bestOf(candidates);
  } else {
    for (const auto& c : candidates)
      if (c.score.method == methodName(options.method) && !c.score.failed) start = &c;
  }
  if (!start)
    throw Error(std::string("hand-eye calibration failed: ") +
                (options.method == HandEyeMethod::Refined ? "no closed form" : methodName(options.method)) +
                " gave a rotation for these poses (are they degenerate?)");
  s.start = start->score.method;
  s.hand_eye = start->P;
  s.target = start->Q;
  if (options.method == HandEyeMethod::Refined) {
    const detail::Refinement ref = detail::refine(eq, start->P, start->Q, options.max_iterations);
    s.hand_eye = ref.P;
    s.target = ref.Q;
    s.iterations = ref.iterations;
  }
  return s;
}

HandEyeResult calibrateHandEye(const std::vector<PosePair>& pairs, const HandEyeOptions& options, Progress* progress) {
  if (pairs.size() < 3)
    throw Error(
        "hand-eye calibration needs at least 3 pose pairs (better 10 to 20) with rotations about two "
        "different axes; got " +
        std::to_string(pairs.size()));
  checkFinite(pairs);
  HandEyeResult r;
  r.setup = options.setup;
  r.method = options.method;
  const MotionSpread spread = motionSpread(pairs);
  r.largest_rotation_deg = spread.largest_deg;
  r.second_axis_rotation_deg = spread.second_axis_deg;
  checkMotions(spread, r.warnings);
  reportProgress(progress, 0.0, "hand-eye");
  const HandEyeSolution s = solveHandEye(pairs, options);
  r.hand_eye = s.hand_eye;
  r.target = s.target;
  r.start = s.start;
  r.iterations = s.iterations;
  r.closed_forms = s.closed_forms;
  double r2 = 0, t2 = 0;
  for (const auto& p : pairs) {
    r.poses.push_back(poseResidual(p, r.hand_eye, r.target, options.setup));
    r2 += r.poses.back().rotation_deg * r.poses.back().rotation_deg;
    t2 += r.poses.back().translation * r.poses.back().translation;
  }
  r.rms_rotation_deg = std::sqrt(r2 / double(pairs.size()));
  r.rms_translation = std::sqrt(t2 / double(pairs.size()));
  if (options.leave_one_out && pairs.size() >= 4) {
    leaveOneOut(pairs, options, r, progress);
    flagSuspicious(options, r);
  } else if (pairs.size() < 4) {
    r.warnings.push_back("with " + std::to_string(pairs.size()) +
                         " pose pairs a bad pose cannot be detected; use 10 to 20");
  }
  warnIfWorseThanAnother(r);
  if (r.rms_translation > 0.01 || r.rms_rotation_deg > 1.0)
    r.warnings.push_back("the pose pairs do not agree (rms " +
                         fmt("%.1f mm, %.2f deg", r.rms_translation * 1000, r.rms_rotation_deg) +
                         "): check that each row is the flange in the base, then the target in "
                         "the camera, in metres, with quaternions w x y z, and the setup (--eye-to-hand)");
  reportProgress(progress, 1.0, "hand-eye");
  return r;
}

}  // namespace seamline::calib
