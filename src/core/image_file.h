#pragma once
// Images on disk: the recordings' depth and colour PNGs and the calibration
// board's photographs (PNG or JPEG). libpng and libjpeg directly, not
// OpenCV's imgcodecs: linking that pulls in GDAL and about 120 libraries,
// which cost every run of seamline-cli 90 ms before main (docs/benchmarks.md).
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace seamline {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major
};

struct DepthImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth;  // row-major, the file's values unchanged
};

// A PNG (any bit depth, grey, palette or colour; alpha is dropped) or a JPEG,
// told apart by their signatures. Throws Error naming the file and what is wrong.
RgbImage readRgbImage(const std::string& path);
// A 16-bit greyscale PNG, its values exactly; any other image is an Error.
DepthImage readDepthPng(const std::string& path);

// PNG files' bytes: 16-bit greyscale (the values exactly), 8-bit RGB.
std::vector<unsigned char> encodeDepthPng(const std::uint16_t* depth, int width, int height);
std::vector<unsigned char> encodeRgbPng(const Rgb* pixels, int width, int height);

}  // namespace seamline
