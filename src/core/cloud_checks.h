#pragma once
// Checks of a loaded cloud before a pipeline runs: its units, and whether the
// hash grids' 21-bit cell keys can hold its extent.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace seamline {

struct CloudExtent {
  std::size_t finite = 0;
  // The box of the central 98 % of the points per axis (flying pixels and random
  // outliers do not stretch it).
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  // Typical distance between neighbouring points, from the box's two largest
  // sides and the count (a scan is a surface).
  double spacing = 0;
};

CloudExtent measureExtent(const PointCloud& cloud);

// Throws Error when the cloud's size and point spacing say millimetres (or
// another unit far below a metre): the message names the fix, --scale 0.001.
void checkCloudIsInMetres(const PointCloud& cloud, const std::string& name);

// Clouds meant to be concatenated (several views of one part, registered into
// one frame): a warning for each cloud that shares less than 10 % of its
// occupied 2 cm cells (or cells of four times its point spacing, if larger) with
// the others, naming both and the share; such clouds were most likely not
// registered, and their union gives seams between unrelated surfaces.
std::vector<std::string> overlapWarnings(const std::vector<PointCloud>& clouds, const std::vector<std::string>& names);

// Multiplies every coordinate and the sensor origin by `factor`.
void scaleCloud(PointCloud& cloud, double factor);

// Cell keys hold 21 bits per axis: +-2^20 cells of side `cell` around `origin`
// (the first point for the edge pipeline's voxel grid, 0 for the colour seams).
// Throws Error naming `key` (the config key of the cell size) when a point of
// `indices` (all finite points when null) lies beyond; beyond, keys wrap silently
// and unrelated points would share a cell.
void checkCellRange(const PointCloud& cloud, const std::vector<std::uint32_t>* indices, const Eigen::Vector3d& origin,
                    double cell, const std::string& key);
// The same for points within the box [lo, hi].
void checkCellRange(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Eigen::Vector3d& origin, double cell,
                    const std::string& key);

}  // namespace seamline
