// core/image_file against OpenCV's imgcodecs, which the programs used before:
// the same values read and written, and a clear error for what is no image.
#include <gtest/gtest.h>

#include <png.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "core/errors.h"
#include "core/image_file.h"

namespace seamline {
namespace {

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "image_file_" + name; }

void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

cv::Mat randomDepth(int w, int h) {
  cv::Mat m(h, w, CV_16UC1);
  cv::randu(m, cv::Scalar(0), cv::Scalar(65535));
  m.at<std::uint16_t>(0, 0) = 65535;  // both ends of the range
  m.at<std::uint16_t>(0, 1) = 0;
  return m;
}

std::string errorOf(void (*f)(const std::string&), const std::string& path) {
  try {
    f(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "(read)";
}

TEST(ImageFile, ReadsOpenCvsSixteenBitDepthExactly) {
  const cv::Mat depth = randomDepth(37, 21);
  const std::string path = tempPath("depth_cv.png");
  ASSERT_TRUE(cv::imwrite(path, depth));
  const DepthImage d = readDepthPng(path);
  ASSERT_EQ(d.width, 37);
  ASSERT_EQ(d.height, 21);
  for (int y = 0; y < 21; ++y)
    for (int x = 0; x < 37; ++x) ASSERT_EQ(d.depth[std::size_t(y) * 37 + x], depth.at<std::uint16_t>(y, x));
}

TEST(ImageFile, WritesSixteenBitDepthOpenCvReadsExactly) {
  const cv::Mat depth = randomDepth(40, 30);
  std::vector<std::uint16_t> values(depth.begin<std::uint16_t>(), depth.end<std::uint16_t>());
  const std::string path = tempPath("depth_ours.png");
  writeBytes(path, encodeDepthPng(values.data(), 40, 30));
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(back, depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(readDepthPng(path).depth, values);  // and ours
}

TEST(ImageFile, ColourPngBothWays) {
  cv::Mat bgr(17, 23, CV_8UC3);
  cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(256));
  const std::string cvPath = tempPath("rgb_cv.png");
  ASSERT_TRUE(cv::imwrite(cvPath, bgr));
  const RgbImage img = readRgbImage(cvPath);
  ASSERT_EQ(img.width, 23);
  ASSERT_EQ(img.height, 17);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 23; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      const Rgb q = img.pixels[std::size_t(y) * 23 + x];
      ASSERT_TRUE(q.r == p[2] && q.g == p[1] && q.b == p[0]) << x << "," << y;
    }
  const std::string ourPath = tempPath("rgb_ours.png");
  writeBytes(ourPath, encodeRgbPng(img.pixels.data(), 23, 17));
  EXPECT_EQ(cv::norm(cv::imread(ourPath, cv::IMREAD_COLOR), bgr, cv::NORM_INF), 0.0);
}

// Noise does not compress: the encoder's worst-case buffer holds it.
TEST(ImageFile, IncompressibleImagesFitTheBuffer) {
  std::mt19937 rng(7);
  std::vector<Rgb> noise(1200 * 900);
  for (auto& p : noise) p = Rgb{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
  const std::string path = tempPath("noise.png");
  writeBytes(path, encodeRgbPng(noise.data(), 1200, 900));
  const RgbImage back = readRgbImage(path);
  ASSERT_EQ(back.pixels.size(), noise.size());
  EXPECT_EQ(0, std::memcmp(back.pixels.data(), noise.data(), noise.size() * 3));
  std::vector<std::uint16_t> depth(640 * 480);
  for (auto& d : depth) d = std::uint16_t(rng());
  writeBytes(path, encodeDepthPng(depth.data(), 640, 480));
  EXPECT_EQ(readDepthPng(path).depth, depth);
}

// A grey PNG becomes grey RGB; a JPEG decodes as OpenCV decodes it (the same
// libjpeg: within one level).
TEST(ImageFile, GreyPngAndJpegAsOpenCvReadsThem) {
  cv::Mat grey(12, 16, CV_8UC1);
  cv::randu(grey, cv::Scalar(0), cv::Scalar(256));
  const std::string greyPath = tempPath("grey.png");
  ASSERT_TRUE(cv::imwrite(greyPath, grey));
  const RgbImage g = readRgbImage(greyPath);
  ASSERT_EQ(g.pixels.size(), 12u * 16u);
  for (int k = 0; k < 12 * 16; ++k) {
    const std::uint8_t v = grey.at<std::uint8_t>(k / 16, k % 16);
    ASSERT_TRUE(g.pixels[k].r == v && g.pixels[k].g == v && g.pixels[k].b == v);
  }
  cv::Mat bgr(48, 64, CV_8UC3);
  cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(256));
  const std::string jpgPath = tempPath("photo.jpg");
  ASSERT_TRUE(cv::imwrite(jpgPath, bgr));
  const cv::Mat ref = cv::imread(jpgPath, cv::IMREAD_COLOR);
  const RgbImage j = readRgbImage(jpgPath);
  ASSERT_EQ(j.width, 64);
  ASSERT_EQ(j.height, 48);
  int worst = 0;
  for (int k = 0; k < 64 * 48; ++k) {
    const cv::Vec3b p = ref.at<cv::Vec3b>(k / 64, k % 64);
    worst = std::max(
        {worst, std::abs(j.pixels[k].r - p[2]), std::abs(j.pixels[k].g - p[1]), std::abs(j.pixels[k].b - p[0])});
  }
  EXPECT_LE(worst, 1);
}

// A 16-bit grey PNG with a gAMA chunk (image tools write one): the depths as
// stored, not converted to linear light (libpng's simplified reader did).
TEST(ImageFile, DepthWithAGammaChunkKeepsItsValues) {
  const std::string path = tempPath("depth_gamma.png");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 3, 2, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_gAMA(png, info, 0.45455);
  png_write_info(png, info);
  const std::uint16_t values[6] = {0, 1000, 12345, 30000, 50000, 65535};
  for (int y = 0; y < 2; ++y) {
    unsigned char row[6];
    for (int x = 0; x < 3; ++x) {
      row[2 * x] = static_cast<unsigned char>(values[3 * y + x] >> 8);
      row[2 * x + 1] = static_cast<unsigned char>(values[3 * y + x] & 0xFF);
    }
    png_write_row(png, row);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  const DepthImage d = readDepthPng(path);
  EXPECT_EQ(d.depth, std::vector<std::uint16_t>(values, values + 6));
}

// Alpha is dropped, as OpenCV's IMREAD_COLOR drops it: a transparent pixel
// keeps its colour (not blended onto black).
TEST(ImageFile, AlphaIsDroppedNotBlended) {
  cv::Mat bgra(6, 5, CV_8UC4);
  cv::randu(bgra, cv::Scalar::all(0), cv::Scalar::all(256));
  bgra.at<cv::Vec4b>(0, 0)[3] = 0;
  const std::string path = tempPath("rgba.png");
  ASSERT_TRUE(cv::imwrite(path, bgra));
  const cv::Mat ref = cv::imread(path, cv::IMREAD_COLOR);
  const RgbImage img = readRgbImage(path);
  for (int k = 0; k < 30; ++k) {
    const cv::Vec3b p = ref.at<cv::Vec3b>(k / 5, k % 5);
    ASSERT_TRUE(img.pixels[k].r == p[2] && img.pixels[k].g == p[1] && img.pixels[k].b == p[0]) << k;
  }
}

TEST(ImageFile, WhatIsNoImageIsAClearError) {
  auto rgb = [](const std::string& p) { readRgbImage(p); };
  auto depth = [](const std::string& p) { readDepthPng(p); };
  EXPECT_NE(errorOf(rgb, tempPath("missing.png")).find("cannot read the image"), std::string::npos);
  const std::string garbage = tempPath("garbage.png");
  writeBytes(garbage, {'g', 'a', 'r', 'b', 'a', 'g', 'e', '\n'});
  EXPECT_NE(errorOf(rgb, garbage).find("not a PNG or JPEG"), std::string::npos) << errorOf(rgb, garbage);
  EXPECT_NE(errorOf(depth, garbage).find("is not a PNG"), std::string::npos);
  // A PNG cut short: libpng's message, no crash.
  cv::Mat bgr(40, 40, CV_8UC3, cv::Scalar(1, 2, 3));
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", bgr, png));
  png.resize(png.size() / 2);
  const std::string cut = tempPath("cut.png");
  writeBytes(cut, png);
  EXPECT_NE(errorOf(rgb, cut).find("cannot read the image"), std::string::npos) << errorOf(rgb, cut);
  // A JPEG cut short decodes as grey with a warning only: an error here.
  std::vector<unsigned char> jpg;
  ASSERT_TRUE(cv::imencode(".jpg", bgr, jpg));
  jpg.resize(jpg.size() / 2);
  const std::string cutJpg = tempPath("cut.jpg");
  writeBytes(cutJpg, jpg);
  EXPECT_NE(errorOf(rgb, cutJpg).find("cannot decode the JPEG image"), std::string::npos) << errorOf(rgb, cutJpg);
  // An 8-bit PNG is no depth image: its values were never depths.
  const std::string eight = tempPath("eight.png");
  ASSERT_TRUE(cv::imwrite(eight, cv::Mat(4, 4, CV_8UC1, cv::Scalar(9))));
  EXPECT_NE(errorOf(depth, eight).find("not a 16-bit greyscale PNG"), std::string::npos) << errorOf(depth, eight);
  EXPECT_THROW(encodeDepthPng(nullptr, 0, 3), Error);
}

}  // namespace
}  // namespace seamline
