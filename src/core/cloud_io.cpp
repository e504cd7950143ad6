#include "core/cloud_io.h"

#include <sys/stat.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/cloud_readers.h"
#include "core/errors.h"
#include "core/number_cast.h"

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
        if (cloud.points.empty() && v.empty()) {
          v.clear();
          break;
        }  // a header row
        throw Error("'" + path + "' line " + std::to_string(lineNo) + ": '" + tok + "' is not a number");
      }
      v.push_back(d);
    }
    if (v.empty()) continue;
    if (v.size() != 3 && v.size() != 6)
      throw Error("'" + path + "' line " + std::to_string(lineNo) +
                  ": expected 3 (x y z) or 6 (x y z r g b) numbers, got " + std::to_string(v.size()));
    if (columns < 0) columns = static_cast<int>(v.size());
    if (static_cast<int>(v.size()) != columns)
      throw Error("'" + path + "' line " + std::to_string(lineNo) + ": mixes 3- and 6-column rows");
    Eigen::Vector3f p;
    for (int k = 0; k < 3; ++k) {
      const std::optional<float> c = floatOf(v[k]);
      if (!c)
        throw Error("'" + path + "' line " + std::to_string(lineNo) + ": " + "xyz"[k] +
                    " is beyond the range of a float");
      p[k] = *c;
    }
    cloud.points.push_back(p);
    if (columns == 6) cloud.colors.push_back(Rgb{channelOf(v[3]), channelOf(v[4]), channelOf(v[5])});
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
  if (ext == "pcd") {
    cloud = detail::readPcd(path);
  } else if (ext == "ply") {
    cloud = detail::readPly(path);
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
    if (c.robot_frame != clouds.front().robot_frame)
      throw Error("the clouds mix the robot base (merged clouds) and sensor frames; give clouds of one frame");
  }
  out.robot_frame = clouds.front().robot_frame;
  out.points.reserve(total);
  if (allColour) out.colors.reserve(total);
  for (const auto& c : clouds) {
    // Each input keeps its own viewpoint(s), so that the free-space side of a
    // surface is judged from the sensor that saw it.
    const auto offset = static_cast<std::uint32_t>(out.points.size());
    if (c.views.empty()) {
      out.views.push_back({offset, c.sensor_origin});
    } else {
      for (const auto& v : c.views) out.views.push_back({offset + v.begin, v.origin});
    }
    out.points.insert(out.points.end(), c.points.begin(), c.points.end());
    if (allColour) out.colors.insert(out.colors.end(), c.colors.begin(), c.colors.end());
  }
  out.sensor_origin = clouds.front().sensor_origin;
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  return out;
}

namespace {

// Several sensor positions (a merged cloud): each point's is written as fields
// vp_x vp_y vp_z, which other tools read as any extra field.
bool perPointViewpoints(const PointCloud& cloud) {
  for (const auto& v : cloud.views)
    if (v.origin != cloud.views.front().origin) return true;
  return false;
}

}  // namespace

void writePcd(const PointCloud& cloud, std::ostream& out) {
  const bool colour = cloud.hasColor();
  const bool vp = perPointViewpoints(cloud);
  const std::uint32_t width = cloud.isOrganized() ? cloud.width : static_cast<std::uint32_t>(cloud.size());
  const std::uint32_t height = cloud.isOrganized() ? cloud.height : 1;
  out << "# .PCD v0.7 - Point Cloud Data file format (written by Seamline)\n"
      << (cloud.robot_frame ? "# frame: robot\n" : "") << "VERSION 0.7\n"
      << "FIELDS x y z" << (colour ? " rgb" : "") << (vp ? " vp_x vp_y vp_z" : "") << "\n"
      << "SIZE 4 4 4" << (colour ? " 4" : "") << (vp ? " 4 4 4" : "") << "\n"
      << "TYPE F F F" << (colour ? " U" : "") << (vp ? " F F F" : "") << "\n"
      << "COUNT 1 1 1" << (colour ? " 1" : "") << (vp ? " 1 1 1" : "") << "\n"
      << "WIDTH " << width << "\nHEIGHT " << height << "\n"
      << "VIEWPOINT " << cloud.sensor_origin.x() << ' ' << cloud.sensor_origin.y() << ' ' << cloud.sensor_origin.z()
      << ' ' << cloud.sensor_orientation.w() << ' ' << cloud.sensor_orientation.x() << ' '
      << cloud.sensor_orientation.y() << ' ' << cloud.sensor_orientation.z() << "\n"
      << "POINTS " << cloud.size() << "\nDATA binary\n";
  const std::size_t stride = 12 + (colour ? 4 : 0) + (vp ? 12 : 0);
  std::vector<char> buffer(stride * std::min<std::size_t>(cloud.size(), 65536));
  std::size_t view = 0;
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
      if (vp) {
        while (view + 1 < cloud.views.size() && cloud.views[view + 1].begin <= start + k) ++view;
        std::memcpy(dst + (colour ? 16 : 12), cloud.views[view].origin.data(), 12);
      }
    }
    out.write(buffer.data(), static_cast<std::streamsize>(count * stride));
  }
}

void saveCloudPcd(const PointCloud& cloud, const std::string& path) {
  writeFileAtomically(
      path, [&](std::ostream& out) { writePcd(cloud, out); }, true);
}

std::size_t countFinite(const PointCloud& cloud) {
  return static_cast<std::size_t>(
      std::count_if(cloud.points.begin(), cloud.points.end(), [](const Eigen::Vector3f& p) { return isFinite(p); }));
}

}  // namespace seamline
