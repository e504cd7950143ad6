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

// OpenCV's own bound: a header asking for more is refused before anything is
// allocated (a JPEG's may ask for 65500 x 65500 pixels, 12.9 GB).
constexpr std::uint64_t kMaxPixels = std::uint64_t(1) << 30;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::unique_ptr<std::FILE, FileCloser> openImage(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    const int err = errno;
    throw Error("cannot read the image '" + path + "': " + std::strerror(err));
  }
  return f;
}

enum class Kind { Png, Jpeg, Other };

Kind kindOf(std::FILE* f) {
  unsigned char sig[8] = {};
  const std::size_t n = std::fread(sig, 1, 8, f);
  std::rewind(f);
  if (n == 8 && png_sig_cmp(sig, 0, 8) == 0) return Kind::Png;
  if (n >= 3 && sig[0] == 0xFF && sig[1] == 0xD8 && sig[2] == 0xFF) return Kind::Jpeg;
  return Kind::Other;
}

void checkSize(std::uint64_t width, std::uint64_t height, const std::string& path) {
  if (width * height > kMaxPixels)
    throw Error("the image '" + path + "' is " + std::to_string(width) + "x" + std::to_string(height) +
                " px, more than 2^30 pixels");
}

// --- PNG, colour: the simplified libpng API, which handles libpng's errors
// itself (no longjmp through our frames) and converts any PNG to RGBA. Alpha
// is read and dropped, not composited (RGB output would blend transparent
// pixels onto the buffer's black). A 16-bit file is scaled to 8 bits with
// rounding (at most one level from a reader that keeps the high byte), taken
// as sRGB when it has no gamma chunk (PNG_IMAGE_FLAG_16BIT_sRGB), as 8-bit
// files are.
RgbImage readRgbPng(std::FILE* f, const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_stdio(&image, f))
    throw Error("cannot read the image '" + path + "': " + image.message);
  // libpng frees its state when finish_read ends or fails; until then this does.
  struct Guard {
    png_image* image;
    ~Guard() {
      if (image) png_image_free(image);
    }
  } guard{&image};
  checkSize(image.width, image.height, path);
  image.format = PNG_FORMAT_RGBA;
  image.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  std::vector<unsigned char> rgba(std::size_t(image.width) * image.height * 4);
  guard.image = nullptr;
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr))
    throw Error("cannot read the image '" + path + "': " + image.message);
  RgbImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.pixels.resize(rgba.size() / 4);
  for (std::size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = Rgb{rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]};
  return out;
}

// --- PNG, depth: libpng's classic API, which applies no gamma (the simplified
// one converts a 16-bit file with a gAMA or sRGB chunk, as image tools write,
// to linear light: depths that were never measured). Its errors longjmp back
// to the setjmp of the function that made the call; those functions hold no
// C++ object, and the caller owns every buffer (PngRead, the rows).
struct PngRead {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[200] = "";
  ~PngRead() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

void pngFail(png_structp png, png_const_charp msg) {
  auto* r = static_cast<PngRead*>(png_get_error_ptr(png));
  std::snprintf(r->message, sizeof r->message, "%s", msg);
  png_longjmp(png, 1);
}

void pngWarn(png_structp, png_const_charp) {}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  bool transparency = false;
};

bool readPngHeader(PngRead* r, std::FILE* f, PngHeader* h) {
  if (setjmp(png_jmpbuf(r->png))) return false;
  png_init_io(r->png, f);
  png_read_info(r->png, r->info);
  h->width = png_get_image_width(r->png, r->info);
  h->height = png_get_image_height(r->png, r->info);
  h->bit_depth = png_get_bit_depth(r->png, r->info);
  h->color_type = png_get_color_type(r->png, r->info);
  h->transparency = png_get_valid(r->png, r->info, PNG_INFO_tRNS) != 0;
  return true;
}

bool readPngRows(PngRead* r, png_bytepp rows) {
  if (setjmp(png_jmpbuf(r->png))) return false;
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  png_set_swap(r->png);  // PNG's 16-bit samples are big-endian
#endif
  png_set_interlace_handling(r->png);
  png_read_update_info(r->png, r->info);
  png_read_image(r->png, rows);
  png_read_end(r->png, nullptr);
  return true;
}

// --- JPEG: libjpeg reports errors through error_exit, which must not return:
// it jumps back to the setjmp of the function that made the call. The caller
// owns the decompressor and the pixels, so the jump skips no destructor.
struct JpegRead {
  jpeg_decompress_struct cinfo;
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
  bool created = false;
  ~JpegRead() {
    if (created) jpeg_destroy_decompress(&cinfo);
  }
};

void jpegErrorExit(j_common_ptr cinfo) {
  auto* r = static_cast<JpegRead*>(cinfo->client_data);
  (*cinfo->err->format_message)(cinfo, r->message);
  std::longjmp(r->jump, 1);
}

// Warnings are counted (num_warnings, as libjpeg's own does), not printed.
void jpegQuiet(j_common_ptr cinfo, int level) {
  if (level < 0) ++cinfo->err->num_warnings;
}

bool startJpeg(JpegRead* r, std::FILE* f) {
  r->cinfo.err = jpeg_std_error(&r->mgr);
  r->mgr.error_exit = jpegErrorExit;
  r->mgr.emit_message = jpegQuiet;
  r->cinfo.client_data = r;  // kept by jpeg_create_decompress
  if (setjmp(r->jump)) return false;
  jpeg_create_decompress(&r->cinfo);
  r->created = true;
  jpeg_stdio_src(&r->cinfo, f);
  jpeg_read_header(&r->cinfo, TRUE);
  r->cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&r->cinfo);
  return true;
}

bool readJpegRows(JpegRead* r, Rgb* pixels) {
  if (setjmp(r->jump)) return false;
  jpeg_decompress_struct& c = r->cinfo;
  while (c.output_scanline < c.output_height) {
    JSAMPROW row = reinterpret_cast<JSAMPROW>(pixels + std::size_t(c.output_scanline) * c.output_width);
    jpeg_read_scanlines(&c, &row, 1);
  }
  jpeg_finish_decompress(&c);
  return true;
}

RgbImage readJpeg(std::FILE* f, const std::string& path) {
  static_assert(sizeof(Rgb) == 3, "Rgb is three bytes");
  JpegRead r;
  const std::string cannot = "cannot decode the JPEG image '" + path + "': ";
  if (!startJpeg(&r, f)) throw Error(cannot + r.message);
  checkSize(r.cinfo.output_width, r.cinfo.output_height, path);
  RgbImage out;
  out.width = static_cast<int>(r.cinfo.output_width);
  out.height = static_cast<int>(r.cinfo.output_height);
  out.pixels.resize(std::size_t(out.width) * out.height);
  if (!readJpegRows(&r, out.pixels.data())) throw Error(cannot + r.message);
  // A file cut short decodes as grey from the cut on, with a warning only.
  if (r.mgr.num_warnings > 0) {
    (*r.mgr.format_message)(reinterpret_cast<j_common_ptr>(&r.cinfo), r.message);
    throw Error(cannot + r.message);
  }
  return out;
}

// --- Writing: libpng's classic API with OpenCV's settings for speed (the SUB
// filter, zlib's fastest level, run-length strategy): the recorder writes each
// frame in the grab's thread, and libpng's defaults took twice as long (20
// against 13 ms for a 640x480 depth image, 33 against 16 for colour, and a
// colour file twice the size with the simplified API's fast flag). The bytes
// go into a buffer sized for the worst case, so the write callback allocates
// nothing and throws nothing through libpng; errors longjmp back to
// encodePng's setjmp, which holds no C++ object.
struct PngWrite {
  png_structp png = nullptr;
  png_infop info = nullptr;
  unsigned char* out = nullptr;
  std::size_t capacity = 0, size = 0;
  char message[200] = "";
  ~PngWrite() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

void pngWriteFail(png_structp png, png_const_charp msg) {
  auto* w = static_cast<PngWrite*>(png_get_error_ptr(png));
  std::snprintf(w->message, sizeof w->message, "%s", msg);
  png_longjmp(png, 1);
}

void pngAppend(png_structp png, png_bytep data, png_size_t length) {
  auto* w = static_cast<PngWrite*>(png_get_io_ptr(png));
  if (length > w->capacity - w->size) png_error(png, "the PNG outgrew its worst-case size");
  std::memcpy(w->out + w->size, data, length);
  w->size += length;
}

void pngFlush(png_structp) {}

bool encodePng(PngWrite* w, png_bytepp rows, png_uint_32 width, png_uint_32 height, int bit_depth, int color_type) {
  if (setjmp(png_jmpbuf(w->png))) return false;
  png_set_write_fn(w->png, w, pngAppend, pngFlush);
  png_set_IHDR(w->png, w->info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(w->png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(w->png, 1);
  png_set_compression_strategy(w->png, 3);  // Z_RLE
  png_write_info(w->png, w->info);
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if (bit_depth == 16) png_set_swap(w->png);
#endif
  png_write_image(w->png, rows);
  png_write_end(w->png, nullptr);
  return true;
}

std::vector<unsigned char> writePng(const unsigned char* pixels, int width, int height, int bytes_per_pixel,
                                    int bit_depth, int color_type, const char* what) {
  if (width <= 0 || height <= 0) throw Error(std::string("cannot encode an empty image (") + what + ") as PNG");
  const std::size_t row = std::size_t(width) * bytes_per_pixel;
  const std::size_t raw = (row + 1) * std::size_t(height);
  // zlib's worst case (deflateBound: 0.03 % more) in IDAT chunks of 8 KiB (12
  // bytes each: 0.15 %), the header and the end: 0.4 % and 4 KiB cover them.
  std::vector<unsigned char> bytes(raw + raw / 256 + 4096);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[y] = const_cast<png_bytep>(pixels + std::size_t(y) * row);
  PngWrite w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, pngWriteFail, pngWarn);
  if (w.png) w.info = png_create_info_struct(w.png);
  if (!w.png || !w.info) throw Error(std::string("cannot encode ") + what + " as PNG: out of memory");
  w.out = bytes.data();
  w.capacity = bytes.size();
  if (!encodePng(&w, rows.data(), png_uint_32(width), png_uint_32(height), bit_depth, color_type))
    throw Error(std::string("cannot encode ") + what + " as PNG: " + w.message);
  bytes.resize(w.size);
  return bytes;
}

}  // namespace

RgbImage readRgbImage(const std::string& path) {
  const auto f = openImage(path);
  switch (kindOf(f.get())) {
    case Kind::Png: return readRgbPng(f.get(), path);
    case Kind::Jpeg: return readJpeg(f.get(), path);
    case Kind::Other: break;
  }
  throw Error("cannot read the image '" + path + "': not a PNG or JPEG image");
}

DepthImage readDepthPng(const std::string& path) {
  const auto f = openImage(path);
  if (kindOf(f.get()) != Kind::Png) throw Error("'" + path + "' is not a PNG image");
  PngRead r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r, pngFail, pngWarn);
  if (r.png) r.info = png_create_info_struct(r.png);
  if (!r.png || !r.info) throw Error("cannot read the image '" + path + "': out of memory");
  PngHeader h;
  if (!readPngHeader(&r, f.get(), &h)) throw Error("cannot read the image '" + path + "': " + r.message);
  // The file itself must be 16-bit grey: an 8-bit or colour file widened to
  // 16 bits would give depths that were never measured.
  if (h.bit_depth != 16 || h.color_type != PNG_COLOR_TYPE_GRAY || h.transparency)
    throw Error("'" + path + "' is not a 16-bit greyscale PNG");
  checkSize(h.width, h.height, path);
  DepthImage out;
  out.width = static_cast<int>(h.width);
  out.height = static_cast<int>(h.height);
  out.depth.resize(std::size_t(h.width) * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y)
    rows[y] = reinterpret_cast<png_bytep>(&out.depth[std::size_t(y) * h.width]);
  if (!readPngRows(&r, rows.data())) throw Error("cannot read the image '" + path + "': " + r.message);
  return out;
}

std::vector<unsigned char> encodeDepthPng(const std::uint16_t* depth, int width, int height) {
  return writePng(reinterpret_cast<const unsigned char*>(depth), width, height, 2, 16, PNG_COLOR_TYPE_GRAY,
                  "a depth image");
}

std::vector<unsigned char> encodeRgbPng(const Rgb* pixels, int width, int height) {
  static_assert(sizeof(Rgb) == 3, "Rgb is three bytes");
  return writePng(reinterpret_cast<const unsigned char*>(pixels), width, height, 3, 8, PNG_COLOR_TYPE_RGB,
                  "a colour image");
}

}  // namespace seamline
