#include "core/cloud_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/stat.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline {

namespace {

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Reads one scalar of a PCLPointField as double, whatever its stored type.
double readScalar(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: { std::uint8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return &f;
  return nullptr;
}

PointCloud fromBlob(const pcl::PCLPointCloud2& blob, const std::string& path) {
  const auto* fx = findField(blob, "x");
  const auto* fy = findField(blob, "y");
  const auto* fz = findField(blob, "z");
  if (!fx || !fy || !fz) throw Error("'" + path + "' has no x, y, z fields");
  const auto* frgb = findField(blob, "rgb");
  if (!frgb) frgb = findField(blob, "rgba");
  const auto* fr = findField(blob, "red");
  const auto* fg = findField(blob, "green");
  const auto* fb = findField(blob, "blue");
  const bool separateColour = !frgb && fr && fg && fb;

  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step) throw Error("'" + path + "' is truncated");

  PointCloud cloud;
  cloud.width = blob.width;
  cloud.height = blob.height == 0 ? 1 : blob.height;
  cloud.points.resize(n);
  if (frgb || separateColour) cloud.colors.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* base = blob.data.data() + i * blob.point_step;
    cloud.points[i] = Eigen::Vector3f(static_cast<float>(readScalar(base + fx->offset, fx->datatype)),
                                      static_cast<float>(readScalar(base + fy->offset, fy->datatype)),
                                      static_cast<float>(readScalar(base + fz->offset, fz->datatype)));
    if (frgb) {
      // PCL packs colour as the bits of a float or uint32: 0x00RRGGBB.
      std::uint32_t packed;
      std::memcpy(&packed, base + frgb->offset, 4);
      cloud.colors[i] = Rgb{static_cast<std::uint8_t>((packed >> 16) & 0xff),
                            static_cast<std::uint8_t>((packed >> 8) & 0xff),
                            static_cast<std::uint8_t>(packed & 0xff)};
    } else if (separateColour) {
      auto channel = [&](const pcl::PCLPointField* f) {
        double v = readScalar(base + f->offset, f->datatype);
        if (f->datatype == pcl::PCLPointField::FLOAT32 || f->datatype == pcl::PCLPointField::FLOAT64)
          v = v <= 1.0 ? v * 255.0 : v;
        return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
      };
      cloud.colors[i] = Rgb{channel(fr), channel(fg), channel(fb)};
    }
  }
  return cloud;
}

// PCL's reader crashes on some malformed headers (seen with PCL 1.13 on a file
// without one), so the header is checked here first, and the body's size too.
void checkPcdHeader(const std::string& path, std::uintmax_t fileSize) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  auto bad = [&](const std::string& why) { throw Error("cannot read '" + path + "': not a valid PCD file (" + why + ")"); };
  std::vector<std::string> fields, sizes, types, counts;
  long long width = -1, height = -1, points = -1;
  std::string data;
  std::string line;
  int lines = 0;
  while (data.empty() && std::getline(in, line)) {
    if (++lines > 64) bad("no DATA line in the header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    std::vector<std::string> rest;
    for (std::string w; ls >> w;) rest.push_back(w);
    auto number = [&](const char* what) {
      if (rest.size() != 1) bad(std::string(what) + " needs one number");
      char* end = nullptr;
      const long long v = std::strtoll(rest[0].c_str(), &end, 10);
      if (*end != '\0' || v < 0) bad(std::string(what) + " is not a count");
      return v;
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    else if (key == "FIELDS") fields = rest;
    else if (key == "SIZE") sizes = rest;
    else if (key == "TYPE") types = rest;
    else if (key == "COUNT") counts = rest;
    else if (key == "WIDTH") width = number("WIDTH");
    else if (key == "HEIGHT") height = number("HEIGHT");
    else if (key == "POINTS") points = number("POINTS");
    else if (key == "DATA") data = rest.empty() ? "?" : rest[0];
    else bad("unexpected header line '" + line.substr(0, 40) + "'");
  }
  if (data.empty()) bad("no DATA line in the header");
  if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size())
    bad("FIELDS, SIZE and TYPE do not match");
  if (!counts.empty() && counts.size() != fields.size()) bad("COUNT does not match FIELDS");
  if (width < 0 || height < 0) bad("no WIDTH or HEIGHT");
  if (points >= 0 && points != width * height) bad("POINTS is not WIDTH x HEIGHT");
  long long pointSize = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& sz = sizes[i];
    if (sz != "1" && sz != "2" && sz != "4" && sz != "8") bad("field size " + sz);
    if (types[i] != "F" && types[i] != "I" && types[i] != "U") bad("field type " + types[i]);
    const long long count = counts.empty() ? 1 : std::atoll(counts[i].c_str());
    if (count < 1) bad("field count " + (counts.empty() ? std::string("?") : counts[i]));
    pointSize += std::atoll(sz.c_str()) * count;
  }
  const auto bodyStart = static_cast<std::uintmax_t>(in.tellg());
  const std::uintmax_t n = static_cast<std::uintmax_t>(width) * static_cast<std::uintmax_t>(height);
  if (data == "binary") {
    if (bodyStart + n * static_cast<std::uintmax_t>(pointSize) > fileSize)
      bad("truncated: the body is shorter than " + std::to_string(n) + " points");
  } else if (data == "binary_compressed") {
    std::uint32_t sizes2[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes2), sizeof sizes2);
    if (!in || bodyStart + 8 + sizes2[0] > fileSize) bad("truncated compressed body");
    if (sizes2[1] != n * static_cast<std::uintmax_t>(pointSize)) bad("compressed body has the wrong size");
  } else if (data != "ascii") {
    bad("DATA " + data);
  }
}

PointCloud loadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  PointCloud cloud;
  std::string line;
  std::size_t lineNo = 0;
  int columns = -1;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') {
        if (cloud.points.empty() && v.empty()) { v.clear(); break; }  // a header row
        throw Error("'" + path + "' line " + std::to_string(lineNo) + ": '" + tok +
                    "' is not a number");
      }
      v.push_back(d);
    }
    if (v.empty()) continue;
    if (v.size() != 3 && v.size() != 6)
      throw Error("'" + path + "' line " + std::to_string(lineNo) + ": expected 3 (x y z) or 6 (x y z r g b) numbers, got " +
                  std::to_string(v.size()));
    if (columns < 0) columns = static_cast<int>(v.size());
    if (static_cast<int>(v.size()) != columns)
      throw Error("'" + path + "' line " + std::to_string(lineNo) + ": mixes 3- and 6-column rows");
    cloud.points.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
    if (columns == 6) {
      auto c = [](double x) { return static_cast<std::uint8_t>(std::clamp(x, 0.0, 255.0)); };
      cloud.colors.push_back(Rgb{c(v[3]), c(v[4]), c(v[5])});
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
  return cloud;
}

}  // namespace

PointCloud loadCloud(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw Error("'" + path + "' is a folder, not a cloud file");
  if (st.st_size == 0) throw Error("'" + path + "' is empty");

  const std::string ext = lowerExtension(path);
  PointCloud cloud;
  if (ext == "pcd" || ext == "ply") {
    pcl::PCLPointCloud2 blob;
    Eigen::Vector4f origin = Eigen::Vector4f::Zero();
    Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
    int rc = -1;
    try {
      if (ext == "pcd") {
        checkPcdHeader(path, static_cast<std::uintmax_t>(st.st_size));
        pcl::PCDReader reader;
        int version = 0;
        rc = reader.read(path, blob, origin, orientation, version);
      } else {
        pcl::PLYReader reader;
        int version = 0;
        rc = reader.read(path, blob, origin, orientation, version);
      }
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error("cannot read '" + path + "': " + e.what());
    }
    if (rc < 0) throw Error("cannot read '" + path + "': not a valid " + ext + " file, or truncated");
    cloud = fromBlob(blob, path);
    cloud.sensor_origin = origin.head<3>();
  } else if (ext == "xyz" || ext == "txt" || ext == "asc" || ext == "pts" || ext == "csv") {
    cloud = loadText(path);
  } else {
    throw Error("'" + path + "': unknown cloud format '." + ext + "' (use .pcd, .ply or .xyz)");
  }
  if (cloud.empty()) throw Error("'" + path + "' holds no points");
  return cloud;
}

PointCloud concatenateClouds(std::vector<PointCloud> clouds) {
  if (clouds.empty()) return {};
  if (clouds.size() == 1) return std::move(clouds.front());
  PointCloud out;
  bool allColour = true;
  std::size_t total = 0;
  for (const auto& c : clouds) {
    total += c.size();
    allColour = allColour && c.hasColor();
  }
  out.points.reserve(total);
  if (allColour) out.colors.reserve(total);
  for (const auto& c : clouds) {
    out.points.insert(out.points.end(), c.points.begin(), c.points.end());
    if (allColour) out.colors.insert(out.colors.end(), c.colors.begin(), c.colors.end());
  }
  out.sensor_origin = clouds.front().sensor_origin;
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  return out;
}

void saveCloudPcd(const PointCloud& cloud, const std::string& path) {
  const bool colour = cloud.hasColor();
  const std::uint32_t width = cloud.isOrganized() ? cloud.width : static_cast<std::uint32_t>(cloud.size());
  const std::uint32_t height = cloud.isOrganized() ? cloud.height : 1;
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "# .PCD v0.7 - Point Cloud Data file format (written by Seamline)\n"
        << "VERSION 0.7\n"
        << (colour ? "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                   : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
        << "WIDTH " << width << "\nHEIGHT " << height << "\n"
        << "VIEWPOINT " << cloud.sensor_origin.x() << ' ' << cloud.sensor_origin.y() << ' '
        << cloud.sensor_origin.z() << " 1 0 0 0\n"
        << "POINTS " << cloud.size() << "\nDATA binary\n";
    const std::size_t stride = colour ? 16 : 12;
    std::vector<char> buffer(stride * std::min<std::size_t>(cloud.size(), 65536));
    for (std::size_t start = 0; start < cloud.size(); start += 65536) {
      const std::size_t count = std::min<std::size_t>(65536, cloud.size() - start);
      for (std::size_t k = 0; k < count; ++k) {
        char* dst = buffer.data() + k * stride;
        std::memcpy(dst, cloud.points[start + k].data(), 12);
        if (colour) {
          const Rgb& c = cloud.colors[start + k];
          const std::uint32_t packed = (std::uint32_t(c.r) << 16) | (std::uint32_t(c.g) << 8) | c.b;
          std::memcpy(dst + 12, &packed, 4);
        }
      }
      out.write(buffer.data(), static_cast<std::streamsize>(count * stride));
    }
  }, true);
}

std::size_t countFinite(const PointCloud& cloud) {
  return static_cast<std::size_t>(std::count_if(cloud.points.begin(), cloud.points.end(),
                                                [](const Eigen::Vector3f& p) { return isFinite(p); }));
}

}  // namespace seamline
