#pragma once
// PCL 1.13's point-to-plane ICP on our surface samples, as a PCL user would set
// it up: IterativeClosestPointWithNormals (linear least squares), the same
// correspondence distances as ours (a coarse pass, then a fine one), and PCL's
// surface-normal rejector with our normal-agreement threshold, so that the two
// faces of a thin plate are not matched. The reference for tests and benchmarks.
#include <Eigen/Geometry>

#include <cmath>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/correspondence_rejection_surface_normal.h>
#include <pcl/registration/icp.h>

#include "registration/icp.h"
#include "registration/surface_samples.h"

namespace seamline::testing {

inline pcl::PointCloud<pcl::PointNormal>::Ptr toPcl(const registration::SurfaceSamples& s) {
  pcl::PointCloud<pcl::PointNormal>::Ptr c(new pcl::PointCloud<pcl::PointNormal>);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.normals[i].isZero()) continue;  // PCL's point-to-plane needs a normal everywhere
    pcl::PointNormal p;
    p.x = float(s.points[i].x());
    p.y = float(s.points[i].y());
    p.z = float(s.points[i].z());
    p.normal_x = float(s.normals[i].x());
    p.normal_y = float(s.normals[i].y());
    p.normal_z = float(s.normals[i].z());
    c->push_back(p);
  }
  return c;
}

// The correction (target = correction * source) PCL finds.
inline Eigen::Isometry3d pclPointToPlane(const registration::SurfaceSamples& source,
                                         const registration::SurfaceSamples& target, double voxel,
                                         const registration::IcpOptions& o) {
  const auto src = toPcl(source), tgt = toPcl(target);
  Eigen::Matrix4f total = Eigen::Matrix4f::Identity();
  for (double distance : {o.max_distance, 1.5 * voxel}) {
    pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
    icp.setInputSource(src);
    icp.setInputTarget(tgt);
    icp.setMaxCorrespondenceDistance(distance);
    icp.setMaximumIterations(o.max_iterations);
    // PCL's stop: the squared change of the transform's entries (1e-10: 0.01 mm).
    icp.setTransformationEpsilon(1e-10);
    pcl::registration::CorrespondenceRejectorSurfaceNormal::Ptr normals(
        new pcl::registration::CorrespondenceRejectorSurfaceNormal);
    // The ICP hands the rejector the moved source and its normals each iteration
    // (as PointXYZ and Normal clouds: the container is made for those).
    normals->setThreshold(std::cos(o.max_normal_angle_deg * M_PI / 180));
    icp.addCorrespondenceRejector(normals);
    pcl::PointCloud<pcl::PointNormal> aligned;
    icp.align(aligned, total);
    total = icp.getFinalTransformation();
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.matrix() = total.cast<double>();
  return out;
}

}  // namespace seamline::testing
