#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "core/binary_value.h"
#include "core/cloud_readers.h"
#include "core/errors.h"
#include "core/number_cast.h"

namespace seamline::detail {

namespace {

constexpr long long kMaxPoints = 1LL << 31;

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // within a point record
};

[[noreturn]] void bad(const std::string& path, const std::string& why) {
  throw Error("cannot read '" + path + "': not a valid PCD file (" + why + ")");
}

double scalar(const unsigned char* p, const Field& f) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) return loadAs<float>(p);
      if (f.size == 8) return loadAs<double>(p);
      break;
    case 'I':
      if (f.size == 1) return loadAs<std::int8_t>(p);
      if (f.size == 2) return loadAs<std::int16_t>(p);
      if (f.size == 4) return loadAs<std::int32_t>(p);
      if (f.size == 8) return loadAs<std::int64_t>(p);
      break;
    case 'U':
      if (f.size == 1) return *p;
      if (f.size == 2) return loadAs<std::uint16_t>(p);
      if (f.size == 4) return loadAs<std::uint32_t>(p);
      if (f.size == 8) return loadAs<std::uint64_t>(p);
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// A whole number of a header line (SIZE, COUNT): strtol, not atoi, whose result
// is undefined for a number beyond int.
std::optional<int> headerInt(const std::string& word) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || errno != 0 || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    return std::nullopt;
  return static_cast<int>(v);
}

// A value for a message: %g, not std::to_string's 300 digits of 1e300.
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Rgb unpack(std::uint32_t packed) {
  return Rgb{static_cast<std::uint8_t>((packed >> 16) & 0xff), static_cast<std::uint8_t>((packed >> 8) & 0xff),
             static_cast<std::uint8_t>(packed & 0xff)};
}

// VIEWPOINT tx ty tz qw qx qy qz: the sensor's pose.
void setViewpoint(PointCloud& cloud, const std::vector<double>& viewpoint, const std::string& path) {
  if (viewpoint.size() >= 3) {
    // The sensor origin decides concave and convex: a position, finite.
    for (int k = 0; k < 3; ++k) {
      const std::optional<float> v = floatOf(viewpoint[k]);
      if (!v || !std::isfinite(*v))
        bad(path, "VIEWPOINT " + shortNumber(viewpoint[k]) + " is not a finite position within the float range");
      cloud.sensor_origin[k] = *v;
    }
  }
  if (viewpoint.size() >= 7) {
    // w x y z; kept only when it is a rotation (a zero or non-finite one is left as identity).
    const Eigen::Quaterniond q(viewpoint[3], viewpoint[4], viewpoint[5], viewpoint[6]);
    if (q.coeffs().allFinite() && q.norm() > 1e-6) cloud.sensor_orientation = q.normalized().cast<float>();
  }
}

// Each point's sensor position (fields vp_x vp_y vp_z of a merged cloud): a new
// view where it changes. One position for every point says no more than
// VIEWPOINT would: no views then, that position the sensor origin.
struct ViewpointRuns {
  std::vector<PointCloud::View> views;
  void add(std::size_t i, double x, double y, double z, const std::string& path) {
    const std::optional<float> fx = floatOf(x), fy = floatOf(y), fz = floatOf(z);
    if (!fx || !fy || !fz || !std::isfinite(*fx) || !std::isfinite(*fy) || !std::isfinite(*fz))
      bad(path, "point " + std::to_string(i + 1) + ": vp_x vp_y vp_z is not a finite position");
    const Eigen::Vector3f o(*fx, *fy, *fz);
    if (views.empty() || views.back().origin != o) views.push_back({static_cast<std::uint32_t>(i), o});
  }
  void finish(PointCloud& cloud) {
    if (views.empty()) return;
    cloud.sensor_origin = views.front().origin;
    bool one = true;
    for (const auto& v : views) one = one && v.origin == views.front().origin;
    if (!one) cloud.views = std::move(views);
  }
};

}  // namespace

bool lzfDecompress(const unsigned char* in, std::size_t in_len, unsigned char* out, std::size_t out_len) {
  const unsigned char* ip = in;
  const unsigned char* const in_end = in + in_len;
  unsigned char* op = out;
  unsigned char* const out_end = out + out_len;
  while (ip < in_end) {
    unsigned int ctrl = *ip++;
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      ++ctrl;
      // Lengths, not pointers: with an empty output `out` may be null, and null + n is undefined.
      if (ctrl > static_cast<std::size_t>(out_end - op) || ctrl > static_cast<std::size_t>(in_end - ip)) return false;
      std::memcpy(op, ip, ctrl);
      op += ctrl;
      ip += ctrl;
    } else {  // a back reference
      std::size_t len = ctrl >> 5;
      if (ip >= in_end) return false;
      if (len == 7) {
        len += *ip++;
        if (ip >= in_end) return false;
      }
      const std::size_t back = ((ctrl & 0x1f) << 8) + 1 + *ip++;
      len += 2;
      if (back > static_cast<std::size_t>(op - out) || len > static_cast<std::size_t>(out_end - op)) return false;
      const unsigned char* ref = op - back;
      for (std::size_t k = 0; k < len; ++k) *op++ = *ref++;  // may overlap: byte by byte
    }
  }
  return op == out_end;
}

namespace {

// The header's lines as written; checked and turned into fields afterwards.
struct PcdHeader {
  std::vector<std::string> names, sizes, types, counts;
  long long width = -1, height = -1, points = -1;
  std::string data;  // ascii, binary or binary_compressed
  std::vector<double> viewpoint;
  bool robot_frame = false;
};

// The fields the reader looks for; pointers into the field list, null where absent.
struct KeyFields {
  const Field* x = nullptr;
  const Field* y = nullptr;
  const Field* z = nullptr;
  const Field* rgb = nullptr;  // rgb or rgba of 4 bytes
  const Field* vp[3] = {nullptr, nullptr, nullptr};
  bool per_point_viewpoint = false;
};

// What the body readers share: the layout, the point count and what they fill.
struct PcdBody {
  const std::string& path;
  const std::vector<Field>& fields;
  const KeyFields& key;
  std::size_t n = 0;           // points
  std::size_t point_size = 0;  // bytes of one point record
  PointCloud& cloud;
  ViewpointRuns& viewpoints;
};

long long headerCount(const std::vector<std::string>& rest, const char* what, const std::string& path) {
  if (rest.size() != 1) bad(path, std::string(what) + " needs one number");
  char* end = nullptr;
  const long long v = std::strtoll(rest[0].c_str(), &end, 10);
  if (*end != '\0' || v < 0) bad(path, std::string(what) + " is not a count");
  return v;
}

// Reads up to and including the DATA line; the stream is left at the body.
PcdHeader readHeader(std::istream& in, const std::string& path) {
  PcdHeader h;
  std::string line;
  int lines = 0;
  while (h.data.empty() && std::getline(in, line)) {
    if (++lines > 64) bad(path, "no DATA line in the header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("# frame: robot", 0) == 0) h.robot_frame = true;  // merge's mark
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    std::vector<std::string> rest;
    for (std::string w; ls >> w;) rest.push_back(w);
    if (key == "VERSION") continue;
    if (key == "FIELDS")
      h.names = rest;
    else if (key == "SIZE")
      h.sizes = rest;
    else if (key == "TYPE")
      h.types = rest;
    else if (key == "COUNT")
      h.counts = rest;
    else if (key == "WIDTH")
      h.width = headerCount(rest, "WIDTH", path);
    else if (key == "HEIGHT")
      h.height = headerCount(rest, "HEIGHT", path);
    else if (key == "POINTS")
      h.points = headerCount(rest, "POINTS", path);
    else if (key == "VIEWPOINT") {
      for (const auto& w : rest) {
        char* end = nullptr;
        h.viewpoint.push_back(std::strtod(w.c_str(), &end));
        if (end == w.c_str() || *end != '\0') bad(path, "VIEWPOINT '" + w.substr(0, 40) + "' is not a number");
      }
    } else if (key == "DATA")
      h.data = rest.empty() ? "?" : rest[0];
    else
      bad(path, "unexpected header line '" + line.substr(0, 40) + "'");
  }
  return h;
}

// The header's consistency; a HEIGHT of 0 (an unorganised cloud) becomes 1.
void checkHeader(PcdHeader& h, const std::string& path) {
  if (h.data.empty()) bad(path, "no DATA line in the header");
  if (h.names.empty() || h.sizes.size() != h.names.size() || h.types.size() != h.names.size())
    bad(path, "FIELDS, SIZE and TYPE do not match");
  if (!h.counts.empty() && h.counts.size() != h.names.size()) bad(path, "COUNT does not match FIELDS");
  if (h.width < 0 || h.height < 0) bad(path, "no WIDTH or HEIGHT");
  if (h.height == 0) h.height = 1;
  // Each factor below 2^31 first, so that the product cannot overflow.
  if (h.width > kMaxPoints || h.height > kMaxPoints || h.width * h.height > kMaxPoints)
    bad(path, "WIDTH x HEIGHT is more than 2^31 points");
  if (h.points >= 0 && h.points != h.width * h.height) bad(path, "POINTS is not WIDTH x HEIGHT");
}

// The fields with their offsets in a point record; pointSize gets the record's bytes.
std::vector<Field> fieldLayout(const PcdHeader& h, const std::string& path, std::size_t& pointSize) {
  std::vector<Field> fields;
  pointSize = 0;
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    Field f;
    f.name = h.names[i];
    const std::optional<int> size = headerInt(h.sizes[i]);
    const std::optional<int> count = h.counts.empty() ? 1 : headerInt(h.counts[i]);
    if (!size) bad(path, "field size " + h.sizes[i].substr(0, 40));
    if (!count || *count > 4096) bad(path, "COUNT " + h.counts[i].substr(0, 40) + " of field " + f.name);
    f.size = *size;
    f.type = h.types[i].size() == 1 ? h.types[i][0] : '?';
    f.count = *count;
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8) bad(path, "field size " + h.sizes[i]);
    if (f.type != 'F' && f.type != 'I' && f.type != 'U') bad(path, "field type " + h.types[i]);
    if ((f.type == 'F' && f.size < 4) || f.count < 1) bad(path, "field " + f.name);
    f.offset = pointSize;
    pointSize += static_cast<std::size_t>(f.size) * f.count;
    fields.push_back(f);
  }
  return fields;
}

KeyFields findKeyFields(const std::vector<Field>& fields, const std::string& path) {
  auto find = [&](const char* name) -> const Field* {
    for (const auto& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  };
  KeyFields k;
  k.x = find("x");
  k.y = find("y");
  k.z = find("z");
  if (!k.x || !k.y || !k.z) throw Error("'" + path + "' has no x, y, z fields");
  k.rgb = find("rgb");
  if (!k.rgb) k.rgb = find("rgba");
  if (k.rgb && k.rgb->size != 4) k.rgb = nullptr;
  // Each point's sensor position (a merged cloud, docs/file-formats.md): runs of
  // equal positions become the cloud's views.
  k.vp[0] = find("vp_x");
  k.vp[1] = find("vp_y");
  k.vp[2] = find("vp_z");
  k.per_point_viewpoint = k.vp[0] && k.vp[1] && k.vp[2];
  return k;
}

// A coordinate as the float the cloud stores (NaN stays NaN: a missing point).
float coordinate(double v, const Field* f, std::size_t i, const std::string& path) {
  const std::optional<float> c = floatOf(v);
  if (!c)
    bad(path,
        "point " + std::to_string(i + 1) + ": " + f->name + " = " + shortNumber(v) + " is beyond the range of a float");
  return *c;
}

std::size_t valuesPerPoint(const std::vector<Field>& fields) {
  std::size_t values = 0;
  for (const auto& f : fields) values += static_cast<std::size_t>(f.count);
  return values;
}

// Nothing is allocated for the points before the file is known to hold them:
// a header can claim any number, the bytes on the disk cannot. For
// binary_compressed this reads the compressed and raw sizes into sz.
void checkBodySize(std::istream& in, const std::string& data, const std::vector<Field>& fields, std::size_t n,
                   std::size_t pointSize, std::size_t bodyBytes, std::uint32_t sz[2], const std::string& path) {
  auto claims = [&](const std::string& needs) {
    bad(path, "the header claims " + std::to_string(n) + " points, which need " + needs + ", but the data has " +
                  std::to_string(bodyBytes) + " bytes");
  };
  // n x bytes per point, where a FIELDS line of millions of fields with COUNT
  // 4096 could overflow the product: the claim is compared by division, and
  // the product is formed only once it is known to fit in the file.
  auto needs = [&](std::size_t perPoint, std::size_t less = 0) {
    return n > std::numeric_limits<std::size_t>::max() / perPoint ? std::string("more than 2^64")
                                                                  : std::to_string(n * perPoint - less);
  };
  if (data == "ascii") {
    const std::size_t values = valuesPerPoint(fields);
    // The shortest a point can be written: one digit and one separator per value.
    if (n > 0 && n > (bodyBytes + 1) / (values * 2)) claims("at least " + needs(values * 2, 1) + " bytes");
  } else if (data == "binary") {
    if (n > bodyBytes / pointSize) claims(needs(pointSize) + " bytes");
  } else if (data == "binary_compressed") {
    in.read(reinterpret_cast<char*>(sz), 2 * sizeof(std::uint32_t));
    if (!in || 8 + std::size_t(sz[0]) > bodyBytes) bad(path, "truncated compressed body");
    if (n > std::numeric_limits<std::uint32_t>::max() / pointSize || sz[1] != n * pointSize)
      bad(path, "the compressed body unpacks to " + std::to_string(sz[1]) + " bytes, but " + std::to_string(n) +
                    " points of " + std::to_string(pointSize) + " bytes need " + needs(pointSize));
    // LZF turns 3 input bytes into at most 264 output bytes (a back reference of
    // the longest length): a larger declared size cannot be true.
    if (sz[1] > (std::size_t(sz[0]) + 2) / 3 * 264)
      bad(path, "the compressed body of " + std::to_string(sz[0]) + " bytes cannot unpack to " + std::to_string(sz[1]) +
                    " bytes");
  } else {
    bad(path, "DATA " + data);
  }
}

// An ascii rgb value as the packed 0xRRGGBB it stands for.
std::uint32_t asciiPackedColour(double c, const Field& frgb, std::size_t i, const std::string& path) {
  std::uint32_t packed = 0;
  if (frgb.type == 'F') {
    // The colour's bits packed into a float, as PCL writes rgb.
    const std::optional<float> cf = floatOf(c);
    if (!cf)
      bad(path, "point " + std::to_string(i + 1) + ": rgb " + shortNumber(c) + " is beyond the range of a float");
    std::memcpy(&packed, &*cf, 4);
  } else if (std::isnan(c)) {
    packed = 0;  // as a NaN colour channel elsewhere: black
  } else {
    // The colour written as the number (0xRRGGBB), signed or not by the field's type.
    const std::optional<std::uint32_t> u = frgb.type == 'U' ? wholeOf<std::uint32_t>(c) : std::nullopt;
    const std::optional<std::int32_t> s = frgb.type == 'I' ? wholeOf<std::int32_t>(c) : std::nullopt;
    if (!u && !s)
      bad(path, "point " + std::to_string(i + 1) + ": rgb " + shortNumber(c) +
                    " is not a packed colour (a whole number of 32 bits)");
    packed = u ? *u : static_cast<std::uint32_t>(*s);
  }
  return packed;
}

void readAsciiBody(std::istream& in, PcdBody& b) {
  const KeyFields& key = b.key;
  const std::size_t values = valuesPerPoint(b.fields);
  std::vector<double> v(values);
  // A field's first value among a line's numbers.
  auto at = [&](const Field* f) {
    std::size_t idx = 0;
    for (const auto& g : b.fields) {
      if (&g == f) break;
      idx += static_cast<std::size_t>(g.count);
    }
    return idx;
  };
  const std::size_t ix = at(key.x), iy = at(key.y), iz = at(key.z), ic = key.rgb ? at(key.rgb) : 0;
  const bool vp = key.per_point_viewpoint;
  const std::size_t iv[3] = {vp ? at(key.vp[0]) : 0, vp ? at(key.vp[1]) : 0, vp ? at(key.vp[2]) : 0};
  std::size_t i = 0;
  std::string line;
  while (i < b.n && std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const char* s = line.c_str();
    std::size_t k = 0;
    for (; k < values; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(s, &end);
      if (end == s) break;
      s = end;
    }
    if (k != values) bad(b.path, "data line " + std::to_string(i + 1) + " has too few numbers");
    b.cloud.points[i] = Eigen::Vector3f(coordinate(v[ix], key.x, i, b.path), coordinate(v[iy], key.y, i, b.path),
                                        coordinate(v[iz], key.z, i, b.path));
    if (key.rgb) b.cloud.colors[i] = unpack(asciiPackedColour(v[ic], *key.rgb, i, b.path));
    if (vp) b.viewpoints.add(i, v[iv[0]], v[iv[1]], v[iv[2]], b.path);
    ++i;
  }
  if (i < b.n) bad(b.path, "truncated: " + std::to_string(i) + " of " + std::to_string(b.n) + " points");
}

// Points first .. first + count from binary records at base: point-major with
// stride bytes per point, or field-major (binary_compressed) over all n points.
void fillPoints(PcdBody& b, std::size_t first, std::size_t count, const unsigned char* base, std::size_t stride,
                bool fieldMajor) {
  const KeyFields& key = b.key;
  auto where = [&](const Field* f, std::size_t i) {
    return fieldMajor ? base + b.n * f->offset + i * static_cast<std::size_t>(f->size) * f->count
                      : base + (i - first) * stride + f->offset;
  };
  auto value = [&](const Field* f, std::size_t i) { return scalar(where(f, i), *f); };
  for (std::size_t i = first; i < first + count; ++i) {
    b.cloud.points[i] =
        Eigen::Vector3f(coordinate(value(key.x, i), key.x, i, b.path), coordinate(value(key.y, i), key.y, i, b.path),
                        coordinate(value(key.z, i), key.z, i, b.path));
    if (key.rgb) {
      std::uint32_t packed;
      std::memcpy(&packed, where(key.rgb, i), 4);
      b.cloud.colors[i] = unpack(packed);
    }
    if (key.per_point_viewpoint)
      b.viewpoints.add(i, value(key.vp[0], i), value(key.vp[1], i), value(key.vp[2], i), b.path);
  }
}

void readBinaryBody(std::istream& in, PcdBody& b) {
  // In chunks: the whole body next to the cloud would double the peak memory.
  const std::size_t chunk = 65536;
  std::vector<unsigned char> body(std::min(b.n, chunk) * b.point_size);
  for (std::size_t first = 0; first < b.n; first += chunk) {
    const std::size_t count = std::min(chunk, b.n - first);
    in.read(reinterpret_cast<char*>(body.data()), static_cast<std::streamsize>(count * b.point_size));
    if (!in) bad(b.path, "read error");
    fillPoints(b, first, count, body.data(), b.point_size, false);
  }
}

// sz: the compressed and the raw size, as checkBodySize read them.
void readCompressedBody(std::istream& in, PcdBody& b, const std::uint32_t sz[2]) {
  std::vector<unsigned char> packedBody(sz[0]);
  in.read(reinterpret_cast<char*>(packedBody.data()), sz[0]);
  if (!in) bad(b.path, "read error");
  std::vector<unsigned char> body(sz[1]);
  if (!lzfDecompress(packedBody.data(), packedBody.size(), body.data(), body.size()))
    bad(b.path, "corrupt compressed body");
  // binary_compressed stores each field for all points in turn.
  fillPoints(b, 0, b.n, body.data(), b.point_size, true);
}

}  // namespace

PointCloud readPcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto fileSize = static_cast<std::size_t>(in.tellg());
  in.seekg(0);

  PcdHeader header = readHeader(in, path);
  checkHeader(header, path);
  std::size_t pointSize = 0;
  const std::vector<Field> fields = fieldLayout(header, path, pointSize);
  const KeyFields key = findKeyFields(fields, path);

  const std::size_t n = static_cast<std::size_t>(header.width) * static_cast<std::size_t>(header.height);
  const std::size_t bodyStart = static_cast<std::size_t>(in.tellg());
  const std::size_t bodyBytes = fileSize > bodyStart ? fileSize - bodyStart : 0;
  std::uint32_t sz[2] = {0, 0};  // binary_compressed: compressed and raw size
  checkBodySize(in, header.data, fields, n, pointSize, bodyBytes, sz, path);

  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(header.width);
  cloud.height = static_cast<std::uint32_t>(header.height);
  cloud.robot_frame = header.robot_frame;
  setViewpoint(cloud, header.viewpoint, path);
  cloud.points.resize(n);
  if (key.rgb) cloud.colors.resize(n);
  ViewpointRuns viewpoints;
  PcdBody body{path, fields, key, n, pointSize, cloud, viewpoints};
  if (header.data == "ascii")
    readAsciiBody(in, body);
  else if (header.data == "binary")
    readBinaryBody(in, body);
  else
    readCompressedBody(in, body, sz);
  viewpoints.finish(cloud);
  return cloud;
}

}  // namespace seamline::detail
