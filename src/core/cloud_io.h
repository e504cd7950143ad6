#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "core/types.h"

namespace seamline {

// Loads PCD (ascii, binary, binary_compressed), PLY, or plain text (.xyz, .txt,
// .asc, .pts: "x y z [r g b]" per line). Colour is kept when the file has it;
// organized PCDs stay organized. Throws Error with a plain message otherwise.
PointCloud loadCloud(const std::string& path);

// Step 1 of the edge method: one cloud made of several. A single input is
// returned as it is (organized); several become one unorganized cloud whose
// `views` keep every input's sensor origin (its sensor_origin is the first's).
PointCloud concatenateClouds(std::vector<PointCloud> clouds);

// Binary PCD (x y z [rgb]), organized when the cloud is; written atomically.
void saveCloudPcd(const PointCloud& cloud, const std::string& path);
// The same PCD into a stream (one output of several: OutputSet).
void writePcd(const PointCloud& cloud, std::ostream& out);

// Number of points with finite coordinates.
std::size_t countFinite(const PointCloud& cloud);

}  // namespace seamline
