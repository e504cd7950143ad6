#include "core/image_file.h"

#include <png.h>
// jpeglib.h needs FILE and size_t declared before it.
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include <jpeglib.h>

#include "core/errors.h"

namespace seamline {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::unique_ptr<std::FILE, FileCloser> openImage(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw Error("cannot read the image '" + path + "': " + std::strerror(errno));
  return f;
}

bool isPng(std::FILE* f) {
  unsigned char sig[8] = {};
  const bool png = std::fread(sig, 1, 8, f) == 8 && png_sig_cmp(sig, 0, 8) == 0;
  std::rewind(f);
  return png;
}

// The simplified libpng API: it handles libpng's errors itself (no longjmp
// through our frames) and converts any PNG to the format asked for. A 16-bit
// file without gamma chunks is taken as linear for linear output (its values
// unchanged) and, with `flags` PNG_IMAGE_FLAG_16BIT_sRGB, as sRGB for 8-bit
// output (the high bytes, as other readers give them). On return
// `image.format` is what the file held.
std::vector<unsigned char> readPng(std::FILE* f, const std::string& path, png_uint_32 format, png_uint_32 flags,
                                   png_image& image) {
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_stdio(&image, f))
    throw Error("cannot read the image '" + path + "': " + image.message);
  const png_uint_32 fileFormat = image.format;
  image.format = format;
  image.flags |= flags;
  std::vector<unsigned char> out(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw Error("cannot read the image '" + path + "': " + why);
  }
  image.format = fileFormat;
  return out;
}

// libjpeg reports errors through error_exit, which must not return: it jumps
// back to decodeJpeg's setjmp. No C++ object lives in decodeJpeg's frame, so
// the jump skips no destructor.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpegErrorExit(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

bool decodeJpeg(std::FILE* f, RgbImage* out, JpegError* err) {
  jpeg_decompress_struct cinfo;
  cinfo.err = jpeg_std_error(&err->mgr);
  err->mgr.error_exit = jpegErrorExit;
  if (setjmp(err->jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_stdio_src(&cinfo, f);
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  out->width = static_cast<int>(cinfo.output_width);
  out->height = static_cast<int>(cinfo.output_height);
  out->pixels.resize(std::size_t(cinfo.output_width) * cinfo.output_height);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = reinterpret_cast<JSAMPROW>(&out->pixels[std::size_t(cinfo.output_scanline) * cinfo.output_width]);
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

std::vector<unsigned char> writePng(png_image& image, const void* pixels, const char* what) {
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, nullptr))
    throw Error(std::string("cannot encode ") + what + " as PNG: " + image.message);
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, pixels, 0, nullptr))
    throw Error(std::string("cannot encode ") + what + " as PNG: " + image.message);
  bytes.resize(size);
  return bytes;
}

png_image imageOf(int width, int height, png_uint_32 format) {
  if (width <= 0 || height <= 0) throw Error("cannot encode an empty image as PNG");
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  return image;
}

}  // namespace

RgbImage readRgbImage(const std::string& path) {
  const auto f = openImage(path);
  RgbImage out;
  if (isPng(f.get())) {
    png_image image;
    const std::vector<unsigned char> bytes = readPng(f.get(), path, PNG_FORMAT_RGB, PNG_IMAGE_FLAG_16BIT_sRGB, image);
    out.width = static_cast<int>(image.width);
    out.height = static_cast<int>(image.height);
    out.pixels.resize(bytes.size() / 3);
    std::memcpy(out.pixels.data(), bytes.data(), out.pixels.size() * 3);
    return out;
  }
  JpegError err;
  if (!decodeJpeg(f.get(), &out, &err))
    throw Error("cannot read the image '" + path + "': not a PNG or JPEG image (" + err.message + ")");
  return out;
}

DepthImage readDepthPng(const std::string& path) {
  const auto f = openImage(path);
  if (!isPng(f.get())) throw Error("'" + path + "' is not a PNG image");
  png_image image;
  const std::vector<unsigned char> bytes = readPng(f.get(), path, PNG_FORMAT_LINEAR_Y, 0, image);
  // The file itself must be 16-bit grey: an 8-bit or colour file converted
  // to 16 bits would give depths that were never measured.
  if (image.format != PNG_FORMAT_LINEAR_Y) throw Error("'" + path + "' is not a 16-bit greyscale PNG");
  DepthImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.depth.resize(bytes.size() / 2);
  std::memcpy(out.depth.data(), bytes.data(), out.depth.size() * 2);
  return out;
}

std::vector<unsigned char> encodeDepthPng(const std::uint16_t* depth, int width, int height) {
  png_image image = imageOf(width, height, PNG_FORMAT_LINEAR_Y);
  return writePng(image, depth, "a depth image");
}

std::vector<unsigned char> encodeRgbPng(const Rgb* pixels, int width, int height) {
  static_assert(sizeof(Rgb) == 3, "Rgb is three bytes");
  png_image image = imageOf(width, height, PNG_FORMAT_RGB);
  return writePng(image, pixels, "a colour image");
}

}  // namespace seamline
