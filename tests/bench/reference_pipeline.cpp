#include "reference_pipeline.h"

#include "core/grid_key.h"

#include <chrono>
#include <functional>
#include <limits>
#include <unordered_map>

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace seamline::bench {

namespace {

// The literal loop on `remain`: planes with their models and, per plane, the
// indices (into `origin`'s values) of the SOR survivors among its inliers.
std::vector<edges::Plane> literalLoop(pcl::PointCloud<pcl::PointXYZ>::Ptr remain, std::vector<std::uint32_t> origin,
                                      const ReferenceParams& p,
                                      const std::function<Eigen::Vector3d(std::uint32_t)>& position) {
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
      const Eigen::Vector3d q = position(idx);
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
  return planes;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr keptPoints(const PointCloud& cloud, const edges::CompactIndices& kept) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  out->reserve(kept.size());
  for (std::uint32_t i : kept) {
    const auto& q = cloud.points[i];
    out->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return out;
}

// Voxels for our line stage: a voxel belongs to the plane holding most of its points.
void assignVoxels(const PointCloud& cloud, std::vector<edges::Plane>& planes, const edges::VoxelGrid& grid,
                  const edges::CompactIndices& kept) {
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
}

}  // namespace

std::vector<edges::Plane> referencePlanes(const PointCloud& cloud, const ReferenceParams& p,
                                          const edges::VoxelGrid& grid, const edges::CompactIndices& kept) {
  std::vector<edges::Plane> planes = literalLoop(keptPoints(cloud, kept), kept.toVector(), p, [&](std::uint32_t i) {
    return Eigen::Vector3d(cloud.points[i].cast<double>());
  });
  assignVoxels(cloud, planes, grid, kept);
  return planes;
}

std::vector<edges::Plane> pclUserPlanes(const PointCloud& cloud, const ReferenceParams& p, double leaf,
                                        const edges::VoxelGrid& grid, const edges::CompactIndices& kept, double* ms) {
  const auto t0 = std::chrono::steady_clock::now();
  pcl::PointCloud<pcl::PointXYZ>::Ptr down(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(keptPoints(cloud, kept));
  vg.setLeafSize(static_cast<float>(leaf), static_cast<float>(leaf), static_cast<float>(leaf));
  vg.filter(*down);
  std::vector<std::uint32_t> origin(down->size());
  for (std::size_t k = 0; k < origin.size(); ++k) origin[k] = static_cast<std::uint32_t>(k);
  std::vector<edges::Plane> planes = literalLoop(down, origin, p, [&](std::uint32_t i) {
    const auto& q = (*down)[i];
    return Eigen::Vector3d(q.x, q.y, q.z);
  });
  if (ms) *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // Not timed, for the scoring only: the full-resolution points of each plane are
  // those within the threshold of it in a leaf cell holding one of its downsampled inliers.
  std::unordered_map<std::uint64_t, int> cellPlane;
  for (std::size_t k = 0; k < planes.size(); ++k)
    for (std::uint32_t i : planes[k].inliers) {
      const auto& q = (*down)[i];
      cellPlane.emplace(cellKey(Eigen::Vector3d(q.x, q.y, q.z), leaf), static_cast<int>(k));
    }
  for (auto& pl : planes) pl.inliers.clear();
  for (std::uint32_t i : kept) {
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cellPlane.find(cellKey(q, leaf, dx, dy, dz));
          if (it == cellPlane.end() || std::abs(planes[it->second].model.signedDistance(q)) > p.distance_threshold)
            continue;
          planes[it->second].inliers.push_back(i);
          dx = dy = dz = 2;  // first match
        }
  }
  assignVoxels(cloud, planes, grid, kept);
  return planes;
}

}  // namespace seamline::bench
