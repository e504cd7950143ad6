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
      if (f.size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      if (f.size == 8) { double v; std::memcpy(&v, p, 8); return v; }
      break;
    case 'I':
      if (f.size == 1) { std::int8_t v; std::memcpy(&v, p, 1); return v; }
      if (f.size == 2) { std::int16_t v; std::memcpy(&v, p, 2); return v; }
      if (f.size == 4) { std::int32_t v; std::memcpy(&v, p, 4); return v; }
      if (f.size == 8) { std::int64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
      break;
    case 'U':
      if (f.size == 1) return *p;
      if (f.size == 2) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      if (f.size == 4) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      if (f.size == 8) { std::uint64_t v; std::memcpy(&v, p, 8); return static_cast<double>(v); }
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
      if (!v || !std::isfinite(*v)) bad(path, "VIEWPOINT " + shortNumber(viewpoint[k]) + " is not a finite position within the float range");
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
      if (op + ctrl > out_end || ip + ctrl > in_end) return false;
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
      if (back > static_cast<std::size_t>(op - out) || op + len > out_end) return false;
      const unsigned char* ref = op - back;
      for (std::size_t k = 0; k < len; ++k) *op++ = *ref++;  // may overlap: byte by byte
    }
  }
  return op == out_end;
}

PointCloud readPcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto fileSize = static_cast<std::size_t>(in.tellg());
  in.seekg(0);

  std::vector<Field> fields;
  std::vector<std::string> names, sizes, types, counts;
  long long width = -1, height = -1, points = -1;
  std::string data;
  std::vector<double> viewpoint;
  bool robotFrame = false;
  std::string line;
  int lines = 0;
  while (data.empty() && std::getline(in, line)) {
    if (++lines > 64) bad(path, "no DATA line in the header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("# frame: robot", 0) == 0) robotFrame = true;  // merge's mark
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    std::vector<std::string> rest;
    for (std::string w; ls >> w;) rest.push_back(w);
    auto number = [&](const char* what) {
      if (rest.size() != 1) bad(path, std::string(what) + " needs one number");
      char* end = nullptr;
      const long long v = std::strtoll(rest[0].c_str(), &end, 10);
      if (*end != '\0' || v < 0) bad(path, std::string(what) + " is not a count");
      return v;
    };
    if (key == "VERSION") continue;
    if (key == "FIELDS") names = rest;
    else if (key == "SIZE") sizes = rest;
    else if (key == "TYPE") types = rest;
    else if (key == "COUNT") counts = rest;
    else if (key == "WIDTH") width = number("WIDTH");
    else if (key == "HEIGHT") height = number("HEIGHT");
    else if (key == "POINTS") points = number("POINTS");
    else if (key == "VIEWPOINT") {
      for (const auto& w : rest) {
        char* end = nullptr;
        viewpoint.push_back(std::strtod(w.c_str(), &end));
        if (end == w.c_str() || *end != '\0') bad(path, "VIEWPOINT '" + w.substr(0, 40) + "' is not a number");
      }
    } else if (key == "DATA") data = rest.empty() ? "?" : rest[0];
    else bad(path, "unexpected header line '" + line.substr(0, 40) + "'");
  }
  if (data.empty()) bad(path, "no DATA line in the header");
  if (names.empty() || sizes.size() != names.size() || types.size() != names.size())
    bad(path, "FIELDS, SIZE and TYPE do not match");
  if (!counts.empty() && counts.size() != names.size()) bad(path, "COUNT does not match FIELDS");
  if (width < 0 || height < 0) bad(path, "no WIDTH or HEIGHT");
  if (height == 0) height = 1;
  // Each factor below 2^31 first, so that the product cannot overflow.
  if (width > kMaxPoints || height > kMaxPoints || width * height > kMaxPoints)
    bad(path, "WIDTH x HEIGHT is more than 2^31 points");
  if (points >= 0 && points != width * height) bad(path, "POINTS is not WIDTH x HEIGHT");
  std::size_t pointSize = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    Field f;
    f.name = names[i];
    const std::optional<int> size = headerInt(sizes[i]);
    const std::optional<int> count = counts.empty() ? 1 : headerInt(counts[i]);
    if (!size) bad(path, "field size " + sizes[i].substr(0, 40));
    if (!count || *count > 4096) bad(path, "COUNT " + counts[i].substr(0, 40) + " of field " + f.name);
    f.size = *size;
    f.type = types[i].size() == 1 ? types[i][0] : '?';
    f.count = *count;
    if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8) bad(path, "field size " + sizes[i]);
    if (f.type != 'F' && f.type != 'I' && f.type != 'U') bad(path, "field type " + types[i]);
    if ((f.type == 'F' && f.size < 4) || f.count < 1) bad(path, "field " + f.name);
    f.offset = pointSize;
    pointSize += static_cast<std::size_t>(f.size) * f.count;
    fields.push_back(f);
  }
  auto find = [&](const char* name) -> const Field* {
    for (const auto& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  };
  const Field* fx = find("x");
  const Field* fy = find("y");
  const Field* fz = find("z");
  if (!fx || !fy || !fz) throw Error("'" + path + "' has no x, y, z fields");
  const Field* frgb = find("rgb");
  if (!frgb) frgb = find("rgba");
  if (frgb && frgb->size != 4) frgb = nullptr;
  // Each point's sensor position (a merged cloud, docs/file-formats.md): runs of
  // equal positions become the cloud's views.
  const Field* fvp[3] = {find("vp_x"), find("vp_y"), find("vp_z")};
  const bool perPointViewpoint = fvp[0] && fvp[1] && fvp[2];

  // A coordinate as the float the cloud stores (NaN stays NaN: a missing point).
  auto coordinate = [&](double v, const Field* f, std::size_t i) {
    const std::optional<float> c = floatOf(v);
    if (!c) bad(path, "point " + std::to_string(i + 1) + ": " + f->name + " = " + shortNumber(v) + " is beyond the range of a float");
    return *c;
  };

  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t bodyStart = static_cast<std::size_t>(in.tellg());
  const std::size_t bodyBytes = fileSize > bodyStart ? fileSize - bodyStart : 0;
  // Nothing is allocated for the points before the file is known to hold them:
  // a header can claim any number, the bytes on the disk cannot.
  auto claims = [&](const std::string& needs) {
    bad(path, "the header claims " + std::to_string(n) + " points, which need " + needs + ", but the data has " +
                  std::to_string(bodyBytes) + " bytes");
  };
  std::uint32_t sz[2] = {0, 0};  // binary_compressed: compressed and raw size
  // n x bytes per point, where a FIELDS line of millions of fields with COUNT
  // 4096 could overflow the product: the claim is compared by division, and
  // the product is formed only once it is known to fit in the file.
  auto needs = [&](std::size_t perPoint, std::size_t less = 0) {
    return n > std::numeric_limits<std::size_t>::max() / perPoint ? std::string("more than 2^64")
                                                                   : std::to_string(n * perPoint - less);
  };
  if (data == "ascii") {
    std::size_t values = 0;
    for (const auto& f : fields) values += static_cast<std::size_t>(f.count);
    // The shortest a point can be written: one digit and one separator per value.
    if (n > 0 && n > (bodyBytes + 1) / (values * 2)) claims("at least " + needs(values * 2, 1) + " bytes");
  } else if (data == "binary") {
    if (n > bodyBytes / pointSize) claims(needs(pointSize) + " bytes");
  } else if (data == "binary_compressed") {
    in.read(reinterpret_cast<char*>(sz), sizeof sz);
    if (!in || 8 + std::size_t(sz[0]) > bodyBytes) bad(path, "truncated compressed body");
    if (n > std::numeric_limits<std::uint32_t>::max() / pointSize || sz[1] != n * pointSize)
      bad(path, "the compressed body unpacks to " + std::to_string(sz[1]) + " bytes, but " + std::to_string(n) +
                    " points of " + std::to_string(pointSize) + " bytes need " + needs(pointSize));
    // LZF turns 3 input bytes into at most 264 output bytes (a back reference of
    // the longest length): a larger declared size cannot be true.
    if (sz[1] > (std::size_t(sz[0]) + 2) / 3 * 264)
      bad(path, "the compressed body of " + std::to_string(sz[0]) + " bytes cannot unpack to " +
                    std::to_string(sz[1]) + " bytes");
  } else {
    bad(path, "DATA " + data);
  }

  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(width);
  cloud.height = static_cast<std::uint32_t>(height);
  cloud.robot_frame = robotFrame;
  setViewpoint(cloud, viewpoint, path);
  cloud.points.resize(n);
  if (frgb) cloud.colors.resize(n);
  ViewpointRuns viewpoints;
  if (data == "ascii") {
    std::size_t i = 0;
    std::size_t values = 0;
    for (const auto& f : fields) values += static_cast<std::size_t>(f.count);
    std::vector<double> v(values);
    std::uint32_t packed = 0;
    auto at = [&](const Field* f) {
      std::size_t idx = 0;
      for (const auto& g : fields) {
        if (&g == f) break;
        idx += static_cast<std::size_t>(g.count);
      }
      return idx;
    };
    const std::size_t ix = at(fx), iy = at(fy), iz = at(fz), ic = frgb ? at(frgb) : 0;
    const std::size_t iv[3] = {perPointViewpoint ? at(fvp[0]) : 0, perPointViewpoint ? at(fvp[1]) : 0,
                               perPointViewpoint ? at(fvp[2]) : 0};
    while (i < n && std::getline(in, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const char* s = line.c_str();
      std::size_t k = 0;
      for (; k < values; ++k) {
        char* end = nullptr;
        v[k] = std::strtod(s, &end);
        if (end == s) break;
        s = end;
      }
      if (k != values) bad(path, "data line " + std::to_string(i + 1) + " has too few numbers");
      cloud.points[i] = Eigen::Vector3f(coordinate(v[ix], fx, i), coordinate(v[iy], fy, i), coordinate(v[iz], fz, i));
      if (frgb) {
        const double c = v[ic];
        if (frgb->type == 'F') {
          // The colour's bits packed into a float, as PCL writes rgb.
          const std::optional<float> cf = floatOf(c);
          if (!cf) bad(path, "point " + std::to_string(i + 1) + ": rgb " + shortNumber(c) + " is beyond the range of a float");
          std::memcpy(&packed, &*cf, 4);
        } else if (std::isnan(c)) {
          packed = 0;  // as a NaN colour channel elsewhere: black
        } else {
          // The colour written as the number (0xRRGGBB), signed or not by the field's type.
          const std::optional<std::uint32_t> u = frgb->type == 'U' ? wholeOf<std::uint32_t>(c) : std::nullopt;
          const std::optional<std::int32_t> s = frgb->type == 'I' ? wholeOf<std::int32_t>(c) : std::nullopt;
          if (!u && !s)
            bad(path, "point " + std::to_string(i + 1) + ": rgb " + shortNumber(c) + " is not a packed colour (a whole number of 32 bits)");
          packed = u ? *u : static_cast<std::uint32_t>(*s);
        }
        cloud.colors[i] = unpack(packed);
      }
      if (perPointViewpoint) viewpoints.add(i, v[iv[0]], v[iv[1]], v[iv[2]], path);
      ++i;
    }
    if (i < n) bad(path, "truncated: " + std::to_string(i) + " of " + std::to_string(n) + " points");
    viewpoints.finish(cloud);
    return cloud;
  }

  std::vector<unsigned char> body;
  auto fill = [&](std::size_t first, std::size_t count, const unsigned char* base, std::size_t stride,
                  bool fieldMajor) {
    auto where = [&](const Field* f, std::size_t i) {
      return fieldMajor ? base + n * f->offset + i * static_cast<std::size_t>(f->size) * f->count
                        : base + (i - first) * stride + f->offset;
    };
    for (std::size_t i = first; i < first + count; ++i) {
      cloud.points[i] = Eigen::Vector3f(coordinate(scalar(where(fx, i), *fx), fx, i),
                                        coordinate(scalar(where(fy, i), *fy), fy, i),
                                        coordinate(scalar(where(fz, i), *fz), fz, i));
      if (frgb) {
        std::uint32_t packed;
        std::memcpy(&packed, where(frgb, i), 4);
        cloud.colors[i] = unpack(packed);
      }
      if (perPointViewpoint)
        viewpoints.add(i, scalar(where(fvp[0], i), *fvp[0]), scalar(where(fvp[1], i), *fvp[1]),
                       scalar(where(fvp[2], i), *fvp[2]), path);
    }
  };
  if (data == "binary") {
    // In chunks: the whole body next to the cloud would double the peak memory.
    const std::size_t chunk = 65536;
    body.resize(std::min(n, chunk) * pointSize);
    for (std::size_t first = 0; first < n; first += chunk) {
      const std::size_t count = std::min(chunk, n - first);
      in.read(reinterpret_cast<char*>(body.data()), static_cast<std::streamsize>(count * pointSize));
      if (!in) bad(path, "read error");
      fill(first, count, body.data(), pointSize, false);
    }
  } else {
    std::vector<unsigned char> packedBody(sz[0]);
    in.read(reinterpret_cast<char*>(packedBody.data()), sz[0]);
    if (!in) bad(path, "read error");
    body.resize(sz[1]);
    if (!lzfDecompress(packedBody.data(), packedBody.size(), body.data(), body.size()))
      bad(path, "corrupt compressed body");
    // binary_compressed stores each field for all points in turn.
    fill(0, n, body.data(), pointSize, true);
  }
  viewpoints.finish(cloud);
  return cloud;
}

}  // namespace seamline::detail
