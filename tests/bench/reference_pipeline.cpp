#include "reference_pipeline.h"

#include <limits>

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace seamline::bench {

std::vector<edges::Plane> referencePlanes(const PointCloud& cloud, const ReferenceParams& p,
                                          const edges::VoxelGrid& grid, const std::vector<std::uint32_t>& kept) {
  // Finite points only, remembering where each came from.
  pcl::PointCloud<pcl::PointXYZ>::Ptr remain(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<std::uint32_t> origin;
  for (std::uint32_t i : kept) {
    const auto& q = cloud.points[i];
    remain->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    origin.push_back(i);
  }
  const std::size_t total = remain->size();
  std::vector<edges::Plane> planes;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setMaxIterations(p.max_iterations);
  seg.setDistanceThreshold(p.distance_threshold);
  while (remain->size() > p.stop_fraction * total && planes.size() < 30) {
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coeff;
    seg.setInputCloud(remain);
    seg.segment(*inliers, coeff);
    if (static_cast<int>(inliers->indices.size()) < p.min_plane_points) break;
    pcl::PointCloud<pcl::PointXYZ>::Ptr planeCloud(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(remain);
    extract.setIndices(inliers);
    extract.setNegative(false);
    extract.filter(*planeCloud);
    // SOR on the plane's inliers; keep the survivors' original indices.
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor(true);
    sor.setInputCloud(planeCloud);
    sor.setMeanK(p.sor_mean_k);
    sor.setStddevMulThresh(p.sor_stddev);
    pcl::Indices survivors;
    sor.filter(survivors);

    edges::Plane plane;
    plane.model.normal = Eigen::Vector3d(coeff.values[0], coeff.values[1], coeff.values[2]);
    const double len = plane.model.normal.norm();
    plane.model.normal /= len;
    plane.model.d = coeff.values[3] / len;
    plane.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    plane.max = -plane.min;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int s : survivors) {
      const std::uint32_t idx = origin[inliers->indices[s]];
      plane.inliers.push_back(idx);
      const Eigen::Vector3d q = cloud.points[idx].cast<double>();
      sum += q;
      plane.min = plane.min.cwiseMin(q);
      plane.max = plane.max.cwiseMax(q);
    }
    plane.centroid = sum / std::max<std::size_t>(1, survivors.size());
    planes.push_back(plane);

    extract.setNegative(true);
    pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
    extract.filter(*rest);
    std::vector<std::uint32_t> restOrigin;
    std::vector<bool> isIn(remain->size(), false);
    for (int k : inliers->indices) isIn[k] = true;
    for (std::size_t k = 0; k < remain->size(); ++k)
      if (!isIn[k]) restOrigin.push_back(origin[k]);
    remain = rest;
    origin.swap(restOrigin);
  }

  // Voxels for our line stage: a voxel belongs to the plane holding most of its points.
  std::vector<int> position(cloud.size(), -1);
  for (std::size_t k = 0; k < kept.size(); ++k) position[kept[k]] = static_cast<int>(k);
  std::vector<std::vector<int>> votes(grid.size());
  for (std::size_t pl = 0; pl < planes.size(); ++pl)
    for (std::uint32_t i : planes[pl].inliers) {
      auto& v = votes[grid.pointVoxel()[position[i]]];
      if (v.size() < planes.size()) v.resize(planes.size(), 0);
      ++v[pl];
    }
  for (std::uint32_t vx = 0; vx < grid.size(); ++vx) {
    if (votes[vx].empty()) continue;
    const auto best = std::max_element(votes[vx].begin(), votes[vx].end()) - votes[vx].begin();
    planes[best].voxels.push_back(vx);
  }
  for (std::size_t i = 0; i < planes.size(); ++i) planes[i].id = static_cast<int>(i);
  return planes;
}

}  // namespace seamline::bench
