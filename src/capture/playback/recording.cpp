#include "capture/playback/recording.h"

#include <sys/stat.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "capture/frame_processing.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/image_file.h"

namespace seamline::capture {

namespace {

void makeFolder(const std::string& path) {
  if (mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
    throw Error("cannot create folder '" + path + "': " + std::strerror(errno));
}

std::string frameName(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06zu.png", i);
  return buf;
}

void writePng(const std::string& path, const std::vector<unsigned char>& bytes) {
  writeFileAtomically(
      path,
      [&](std::ostream& o) {
        o.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      },
      true);
}

std::string intrinsicsYaml(const char* key, const Intrinsics& k) {
  std::ostringstream s;
  s.precision(12);
  s << key << ": {width: " << k.width << ", height: " << k.height << ", fx: " << k.fx << ", fy: " << k.fy
    << ", cx: " << k.cx << ", cy: " << k.cy << "}\n";
  return s.str();
}

Intrinsics readIntrinsics(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsMap()) throw Error(where + ": missing intrinsics");
  try {
    Intrinsics k{n["width"].as<int>(), n["height"].as<int>(), n["fx"].as<double>(),
                 n["fy"].as<double>(), n["cx"].as<double>(),  n["cy"].as<double>()};
    if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0)) throw Error(where + ": impossible intrinsics");
    return k;
  } catch (const YAML::Exception& e) {
    throw Error(where + ": intrinsics need width, height, fx, fy, cx, cy (" + e.msg + ")");
  }
}

}  // namespace

Recorder::Recorder(std::string folder) : folder_(std::move(folder)) {
  makeFolder(folder_);
  makeFolder(folder_ + "/rgb");
  makeFolder(folder_ + "/depth");
}

void Recorder::write(const RgbdFrame& f) {
  checkFrameLayout(f);  // the images are written from the buffers with these sizes
  const Intrinsics& d = f.depth_intrinsics;
  if (count_ == 0) {
    std::ostringstream s;
    s.precision(12);
    s << "# seamline recording v1 (TUM RGB-D style)\n"
      << intrinsicsYaml("depth", d) << intrinsicsYaml("color", f.color_intrinsics) << "depth_scale: " << f.depth_scale
      << "  # m per unit\n"
      << "depth_to_color:  # 4x4, rows\n";
    const Eigen::Matrix4d m = f.depth_to_color.matrix();
    for (int r = 0; r < 4; ++r)
      s << "  - [" << m(r, 0) << ", " << m(r, 1) << ", " << m(r, 2) << ", " << m(r, 3) << "]\n";
    const std::string text = s.str();
    writeFileAtomically(folder_ + "/intrinsics.yaml", [&](std::ostream& o) { o << text; });
  }
  const std::string name = frameName(count_);
  writePng(folder_ + "/depth/" + name, encodeDepthPng(f.depth.data(), d.width, d.height));
  if (!f.color.empty()) {
    const Intrinsics& c = f.color_intrinsics;
    writePng(folder_ + "/rgb/" + name, encodeRgbPng(f.color.data(), c.width, c.height));
  }
  char line[128];
  std::snprintf(line, sizeof line, "%.6f %s %s\n", f.timestamp_us * 1e-6,
                f.color.empty() ? "-" : ("rgb/" + name).c_str(), ("depth/" + name).c_str());
  associations_ += line;
  ++count_;
  writeFileAtomically(folder_ + "/associations.txt", [&](std::ostream& o) {
    o << "# timestamp rgb depth\n" << associations_;
  });
}

std::vector<DeviceInfo> PlaybackSource::listDevices() { return {{"DIR", "a recording folder"}}; }

void PlaybackSource::open(const std::string& uri) {
  if (!uri.empty()) folder_ = uri;
  if (folder_.empty()) throw Error("playback needs a recording folder (a folder written by the recorder)");
  const std::string yamlPath = folder_ + "/intrinsics.yaml";
  YAML::Node y;
  try {
    y = YAML::Load(readTextFile(yamlPath));
  } catch (const YAML::Exception& e) {
    throw Error("'" + yamlPath + "' is not valid YAML: " + e.msg);
  }
  // yaml-cpp throws its own exceptions from operator[] on a scalar or a list
  // (BadSubscript) and from as<> (a fuzzer found the first: a file that is one
  // line of text): only a mapping is an index, and every YAML exception while
  // reading it becomes an error naming the file.
  if (!y.IsMap()) throw Error("'" + yamlPath + "' is not a recording's intrinsics (not a YAML mapping)");
  layout_ = RgbdFrame{};
  layout_.depth_intrinsics = readIntrinsics(y["depth"], yamlPath);
  layout_.color_intrinsics = y["color"] ? readIntrinsics(y["color"], yamlPath) : layout_.depth_intrinsics;
  try {
    layout_.depth_scale = y["depth_scale"].as<double>();
  } catch (const YAML::Exception&) {
    throw Error("'" + yamlPath + "' needs depth_scale (metres per depth unit)");
  }
  if (!(layout_.depth_scale > 0)) throw Error("'" + yamlPath + "': depth_scale must be greater than 0");
  if (y["depth_to_color"] && y["depth_to_color"].IsSequence() && y["depth_to_color"].size() == 4) {
    Eigen::Matrix4d m;
    try {
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = y["depth_to_color"][r][c].as<double>();
    } catch (const YAML::Exception& e) {
      throw Error("'" + yamlPath + "': depth_to_color must be 4 rows of 4 numbers (" + e.msg + ")");
    }
    layout_.depth_to_color.matrix() = m;
  }
  entries_.clear();
  std::istringstream in(readTextFile(folder_ + "/associations.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Entry e;
    if (!(ls >> e.timestamp >> e.rgb >> e.depth))
      throw Error("'" + folder_ + "/associations.txt': bad line '" + line + "'");
    entries_.push_back(e);
  }
  if (entries_.empty()) throw Error("'" + folder_ + "' holds no frames");
  next_ = 0;
}

std::vector<VideoMode> PlaybackSource::videoModes() const {
  std::vector<double> steps;
  for (std::size_t i = 1; i < entries_.size(); ++i)
    if (entries_[i].timestamp > entries_[i - 1].timestamp)
      steps.push_back(entries_[i].timestamp - entries_[i - 1].timestamp);
  int fps = 30;
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    fps = static_cast<int>(std::clamp(std::lround(1.0 / steps[steps.size() / 2]), 1L, 1000L));
  }
  return {{layout_.depth_intrinsics.width, layout_.depth_intrinsics.height, fps}};
}

GrabResult PlaybackSource::grab(RgbdFrame& f) {
  if (!running_) return {false, "playback is not started"};
  if (next_ >= entries_.size()) return {false, "end of the recording", true};
  const std::size_t index = next_++;
  const Entry& e = entries_[index];
  // A broken frame is an error naming it: playing on without it would merge a
  // different set of frames than was recorded.
  const std::string which = "frame " + std::to_string(index + 1) + " of " + std::to_string(entries_.size()) +
                            " in the recording '" + folder_ + "': ";
  f = layout_;
  const std::string depthPath = folder_ + "/" + e.depth;
  struct stat st {};
  if (stat(depthPath.c_str(), &st) != 0) return {false, which + "'" + e.depth + "' is missing"};
  const Intrinsics& d = f.depth_intrinsics;
  const std::string depthNeeded =
      which + "'" + e.depth + "' is not a " + std::to_string(d.width) + "x" + std::to_string(d.height) + " 16-bit PNG";
  DepthImage depth;
  try {
    depth = readDepthPng(depthPath);
  } catch (const Error& err) {
    return {false, depthNeeded + " (" + err.what() + ")"};
  }
  if (depth.width != d.width || depth.height != d.height) return {false, depthNeeded};
  f.depth = std::move(depth.depth);
  f.color.clear();
  if (e.rgb != "-") {
    const Intrinsics& c = f.color_intrinsics;
    const std::string colourNeeded = which + "'" + e.rgb + "' is missing or not a " + std::to_string(c.width) + "x" +
                                     std::to_string(c.height) + " colour PNG";
    RgbImage rgb;
    try {
      rgb = readRgbImage(folder_ + "/" + e.rgb);
    } catch (const Error& err) {
      return {false, colourNeeded + " (" + err.what() + ")"};
    }
    if (rgb.width != c.width || rgb.height != c.height) return {false, colourNeeded};
    f.color = std::move(rgb.pixels);
  }
  f.timestamp_us = static_cast<std::uint64_t>(std::llround(e.timestamp * 1e6));
  return {};
}

}  // namespace seamline::capture
