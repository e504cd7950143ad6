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

// The colour tool's "pick colour": limits centred on `picked` over `base`. HSV: hue
// +-10 (OpenCV units; wrapping around red), saturation from 80 below the picked
// one (at least 30) to 255, value open (the thesis left it open: shading
// changes it along a stroke). RGB: each channel +-40.
SeamParams rangesAround(const Rgb& picked, const SeamParams& base);

// The median colour (per channel) of point `index` and its neighbours within
// `radius_px` pixels of an organized cloud (one pixel's colour is noisy); the
// point's own colour in an unorganized cloud. Points without coordinates do not count.
Rgb colourAround(const PointCloud& cloud, std::size_t index, int radius_px = 2);

// 1 for every point with coordinates, within the clipping distance of the sensor
// origin (when set), whose colour matches. Throws Error for a cloud without colour.
std::vector<std::uint8_t> colourMask(const PointCloud& cloud, const SeamParams& params);

// Keeps one blob of the mask (params.blob: 0 = the largest) and drops the rest
// and everything under min_blob_points: pixels within blob_gap_px of each other
// for organized clouds, points within link_distance otherwise. Returns the kept point indices.
std::vector<std::uint32_t> keepBlob(const PointCloud& cloud, const std::vector<std::uint8_t>& mask,
                                    const SeamParams& params, std::size_t* blobs_found = nullptr);

}  // namespace seamline::seam
