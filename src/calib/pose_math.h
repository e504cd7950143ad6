#pragma once
// Rigid poses for the hand-eye calibration: rotation vectors, distances between
// poses, and the mean of several poses. Metres and radians.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace seamline::calib {

// A pose from a translation and a unit quaternion (w x y z).
Eigen::Isometry3d poseFromQuaternion(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);

// The rotation vector (axis times angle, |v| <= pi) of R, and back.
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotationExp(const Eigen::Vector3d& v);

// The angle of R (radians, 0..pi).
double rotationAngle(const Eigen::Matrix3d& R);

// The rotation between two poses (radians) and the distance between their origins (m).
struct PoseDifference {
  double rotation = 0;     // rad
  double translation = 0;  // m
};
PoseDifference poseDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

// The mean of rotations (the chordal L2 mean: the dominant eigenvector of the
// sum of the quaternions' outer products, which does not care about their signs)
// and of translations. Throws nothing; an empty list gives the identity.
Eigen::Isometry3d meanPose(const std::vector<Eigen::Isometry3d>& poses);

// Makes the rotation part exactly orthonormal (after arithmetic or float input).
Eigen::Isometry3d orthonormalised(const Eigen::Isometry3d& pose);

}  // namespace seamline::calib
