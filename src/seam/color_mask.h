#pragma once
#include <cstdint>
#include <vector>

#include "core/config.h"
#include "core/types.h"

namespace seamline::seam {

// OpenCV's 8-bit HSV: H 0-179 (degrees / 2), S and V 0-255.
void rgbToHsv(const Rgb& c, int& h, int& s, int& v);

// True when the colour lies within the limits of `params` (HSV, hue wrapping
// around red when hue.min > hue.max; or per-channel RGB).
bool colourMatches(const Rgb& c, const SeamParams& params);

// 1 for every point with coordinates, within the clipping distance of the sensor
// origin (when set), whose colour matches. Throws Error for a cloud without colour.
std::vector<std::uint8_t> colourMask(const PointCloud& cloud, const SeamParams& params);

// Keeps one blob of the mask (params.blob: 0 = the largest) and drops the rest
// and everything under min_blob_points: pixels within blob_gap_px of each other
// for organized clouds, points within link_distance otherwise. Returns the kept point indices.
std::vector<std::uint32_t> keepBlob(const PointCloud& cloud, const std::vector<std::uint8_t>& mask,
                                    const SeamParams& params, std::size_t* blobs_found = nullptr);

}  // namespace seamline::seam
