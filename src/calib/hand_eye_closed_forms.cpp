// OpenCV 4.6's closed forms (calib3d): calibrateHandEye and calibrateRobotWorldHandEye.
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>

#include "calib/hand_eye_solvers.h"
#include "calib/pose_math.h"

namespace seamline::calib::detail {

namespace {

cv::Mat rotationMat(const Eigen::Matrix3d& R) {
  cv::Mat m(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.at<double>(r, c) = R(r, c);
  return m;
}

cv::Mat vectorMat(const Eigen::Vector3d& t) {
  cv::Mat m(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) m.at<double>(r, 0) = t(r);
  return m;
}

// OpenCV's outputs as a pose; false when they are not a finite rotation.
bool poseOf(const cv::Mat& R, const cv::Mat& t, Eigen::Isometry3d& out) {
  if (R.rows != 3 || R.cols != 3 || t.total() != 3) return false;
  cv::Mat R64, t64;
  R.convertTo(R64, CV_64F);
  t.convertTo(t64, CV_64F);
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = R64.at<double>(r, c);
    p.translation()(r) = t64.at<double>(r);
  }
  if (!p.matrix().allFinite()) return false;
  const Eigen::Matrix3d& L = p.linear();
  if ((L.transpose() * L - Eigen::Matrix3d::Identity()).norm() > 1e-3 || L.determinant() < 0.5) return false;
  out = orthonormalised(p);
  return true;
}

cv::HandEyeCalibrationMethod cvMethod(HandEyeMethod m) {
  switch (m) {
    case HandEyeMethod::Tsai: return cv::CALIB_HAND_EYE_TSAI;
    case HandEyeMethod::Park: return cv::CALIB_HAND_EYE_PARK;
    case HandEyeMethod::Horaud: return cv::CALIB_HAND_EYE_HORAUD;
    case HandEyeMethod::Andreff: return cv::CALIB_HAND_EYE_ANDREFF;
    case HandEyeMethod::Daniilidis: return cv::CALIB_HAND_EYE_DANIILIDIS;
    case HandEyeMethod::Refined: break;
  }
  return cv::CALIB_HAND_EYE_TSAI;
}

}  // namespace

bool closedForm(HandEyeMethod method, const PoseEquations& eq, Eigen::Isometry3d& P) {
  // OpenCV's gripper2base is G_i^-1, its target2cam C_i, its cam2gripper P.
  std::vector<cv::Mat> Rg, tg, Rc, tc;
  for (std::size_t i = 0; i < eq.G.size(); ++i) {
    const Eigen::Isometry3d Gi = eq.G[i].inverse();
    Rg.push_back(rotationMat(Gi.linear()));
    tg.push_back(vectorMat(Gi.translation()));
    Rc.push_back(rotationMat(eq.C[i].linear()));
    tc.push_back(vectorMat(eq.C[i].translation()));
  }
  cv::Mat R, t;
  try {
    cv::calibrateHandEye(Rg, tg, Rc, tc, R, t, cvMethod(method));
  } catch (const cv::Exception&) {
    return false;
  }
  return poseOf(R, t, P);
}

bool robotWorld(int which, const PoseEquations& eq, Eigen::Isometry3d& P, Eigen::Isometry3d& Q) {
  // OpenCV: world2cam_i base2world = gripper2cam base2gripper_i, i.e. C_i Q^-1 = P^-1 G_i.
  std::vector<cv::Mat> Rw, tw, Rb, tb;
  for (std::size_t i = 0; i < eq.G.size(); ++i) {
    Rw.push_back(rotationMat(eq.C[i].linear()));
    tw.push_back(vectorMat(eq.C[i].translation()));
    Rb.push_back(rotationMat(eq.G[i].linear()));
    tb.push_back(vectorMat(eq.G[i].translation()));
  }
  cv::Mat Rbw, tbw, Rgc, tgc;
  try {
    cv::calibrateRobotWorldHandEye(
        Rw, tw, Rb, tb, Rbw, tbw, Rgc, tgc,
        which == 0 ? cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH : cv::CALIB_ROBOT_WORLD_HAND_EYE_LI);
  } catch (const cv::Exception&) {
    return false;
  }
  Eigen::Isometry3d Qinv, Pinv;
  if (!poseOf(Rbw, tbw, Qinv) || !poseOf(Rgc, tgc, Pinv)) return false;
  P = Pinv.inverse();
  Q = Qinv.inverse();
  return true;
}

}  // namespace seamline::calib::detail
