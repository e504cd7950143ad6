#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "core/types.h"

namespace seamline {

// Loads PCD (ascii, binary, binary_compressed), PLY, or plain text (.xyz, .txt,
// .asc, .pts: "x y z [r g b]" per line). Colour is kept when the file has it;
// organized PCDs stay organized; a PCD's vp_x vp_y vp_z fields (each point's
// sensor position) become `views`. Throws Error with a plain message otherwise.
PointCloud loadCloud(const std::string& path);

// Step 1 of the edge method: one cloud made of several. A single input is
// returned as it is (organized); several become one unorganized cloud whose
// `views` keep every input's sensor origin (its sensor_origin is the first's).
PointCloud concatenateClouds(std::vector<PointCloud> clouds);

// Binary PCD (x y z [rgb] [vp_x vp_y vp_z]), organized when the cloud is;
// written atomically. A cloud of several views with different sensor positions
// (merge) carries each point's as vp_x vp_y vp_z, and loadCloud reads them back
// into `views`; VIEWPOINT is the first view's.
void saveCloudPcd(const PointCloud& cloud, const std::string& path);
// The same PCD into a stream (one output of several: OutputSet).
void writePcd(const PointCloud& cloud, std::ostream& out);

// Number of points with finite coordinates.
std::size_t countFinite(const PointCloud& cloud);

}  // namespace seamline
