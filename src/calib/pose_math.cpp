#include "calib/pose_math.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace seamline::calib {

Eigen::Isometry3d poseFromQuaternion(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = q.normalized().toRotationMatrix();
  p.translation() = t;
  return p;
}

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Eigen::Matrix3d rotationExp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

double rotationAngle(const Eigen::Matrix3d& R) {
  // From the trace, clamped: rounding can take it just beyond [-1, 3].
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  // Near 0 the arccos loses digits; the skew part keeps them.
  const Eigen::Vector3d s(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * s.norm(), c);
}

PoseDifference poseDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return {rotationAngle(a.linear().transpose() * b.linear()), (a.translation() - b.translation()).norm()};
}

Eigen::Isometry3d meanPose(const std::vector<Eigen::Isometry3d>& poses) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (poses.empty()) return m;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const auto& p : poses) {
    const Eigen::Quaterniond q(p.linear());
    const Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
    A += v * v.transpose();
    t += p.translation();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(A);
  const Eigen::Vector4d v = es.eigenvectors().col(3);
  m.linear() = Eigen::Quaterniond(v(0), v(1), v(2), v(3)).normalized().toRotationMatrix();
  m.translation() = t / double(poses.size());
  return m;
}

Eigen::Isometry3d orthonormalised(const Eigen::Isometry3d& pose) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(pose.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) {
    Eigen::Matrix3d U = svd.matrixU();
    U.col(2) *= -1;
    R = U * svd.matrixV().transpose();
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R;
  out.translation() = pose.translation();
  return out;
}

}  // namespace seamline::calib
