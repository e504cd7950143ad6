#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/cloud_readers.h"
#include "core/errors.h"
#include "core/number_cast.h"

namespace seamline::detail {

namespace {

struct Property {
  std::string name;
  int size = 4;
  char kind = 'f';  // f float, i signed, u unsigned
};

[[noreturn]] void bad(const std::string& path, const std::string& why) {
  throw Error("cannot read '" + path + "': not a valid PLY file (" + why + ")");
}

bool typeOf(const std::string& t, Property& p) {
  static const std::pair<const char*, std::pair<int, char>> table[] = {
      {"char", {1, 'i'}},   {"int8", {1, 'i'}},   {"uchar", {1, 'u'}},   {"uint8", {1, 'u'}},
      {"short", {2, 'i'}},  {"int16", {2, 'i'}},  {"ushort", {2, 'u'}},  {"uint16", {2, 'u'}},
      {"int", {4, 'i'}},    {"int32", {4, 'i'}},  {"uint", {4, 'u'}},    {"uint32", {4, 'u'}},
      {"float", {4, 'f'}},  {"float32", {4, 'f'}}, {"double", {8, 'f'}}, {"float64", {8, 'f'}}};
  for (const auto& [name, sk] : table)
    if (t == name) {
      p.size = sk.first;
      p.kind = sk.second;
      return true;
    }
  return false;
}

double binaryValue(const unsigned char* b, const Property& p) {
  switch (p.size) {
    case 1: return p.kind == 'i' ? double(static_cast<std::int8_t>(*b)) : double(*b);
    case 2: {
      if (p.kind == 'i') { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      std::uint16_t v; std::memcpy(&v, b, 2); return v;
    }
    case 4: {
      if (p.kind == 'f') { float v; std::memcpy(&v, b, 4); return v; }
      if (p.kind == 'i') { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      std::uint32_t v; std::memcpy(&v, b, 4); return v;
    }
    default: { double v; std::memcpy(&v, b, 8); return v; }
  }
}

}  // namespace

PointCloud readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply") bad(path, "no 'ply' magic line");
  std::string format;
  long long vertices = -1;
  bool inVertex = false, sawOtherFirst = false;
  std::vector<Property> props;
  int lines = 0;
  while (std::getline(in, line)) {
    if (++lines > 200) bad(path, "no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "end_header") break;
    if (key == "format") ls >> format;
    else if (key == "element") {
      std::string name, countText;
      ls >> name >> countText;
      char* end = nullptr;
      errno = 0;
      const long long count = std::strtoll(countText.c_str(), &end, 10);
      if (name == "vertex") {
        if (vertices >= 0) bad(path, "two vertex elements");
        if (countText.empty() || *end != '\0' || errno != 0 || count < 0)
          bad(path, "vertex count '" + countText + "' is not a whole number");
        if (count > (1LL << 31)) bad(path, "more than 2^31 vertices");
        vertices = count;
        inVertex = true;
      } else {
        if (vertices < 0) sawOtherFirst = true;
        inVertex = false;
      }
    } else if (key == "property" && inVertex) {
      std::string type, name;
      ls >> type;
      if (type == "list") bad(path, "list properties in the vertex element are not supported");
      ls >> name;
      Property p;
      p.name = name;
      if (!typeOf(type, p)) bad(path, "property type '" + type + "'");
      props.push_back(p);
    }
  }
  if (line.rfind("end_header", 0) != 0) bad(path, "no end_header");
  if (vertices < 0) bad(path, "no vertex element");
  if (sawOtherFirst) bad(path, "the vertex element must come first");
  if (format != "ascii" && format != "binary_little_endian")
    throw Error("cannot read '" + path + "': PLY format '" + format + "' is not supported (use ascii or binary_little_endian)");
  auto index = [&](const char* name) {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i].name == name) return static_cast<int>(i);
    return -1;
  };
  const int ix = index("x"), iy = index("y"), iz = index("z");
  if (ix < 0 || iy < 0 || iz < 0) throw Error("'" + path + "' has no x, y, z vertex properties");
  const int ir = index("red"), ig = index("green"), ib = index("blue");
  const bool colour = ir >= 0 && ig >= 0 && ib >= 0;

  const auto n = static_cast<std::size_t>(vertices);
  std::size_t record = 0;
  for (const auto& p : props) record += static_cast<std::size_t>(p.size);
  // Nothing is allocated for the points before the file is known to hold them.
  const auto bodyStart = static_cast<std::size_t>(in.tellg());
  in.seekg(0, std::ios::end);
  const auto fileSize = static_cast<std::size_t>(in.tellg());
  in.seekg(static_cast<std::streamoff>(bodyStart));
  const std::size_t bodyBytes = fileSize > bodyStart ? fileSize - bodyStart : 0;
  const std::size_t least = format == "ascii" ? (n > 0 ? n * props.size() * 2 - 1 : 0) : n * record;
  if (least > bodyBytes)
    bad(path, "the header claims " + std::to_string(n) + " vertices, which need at least " + std::to_string(least) +
                  " bytes, but the data has " + std::to_string(bodyBytes));

  PointCloud cloud;
  cloud.points.resize(n);
  if (colour) cloud.colors.resize(n);
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  std::vector<double> v(props.size());
  auto channel = [&](int i) {
    double c = v[i];
    if (props[i].kind == 'f' && c <= 1.0) c *= 255.0;
    return channelOf(c);  // NaN too: an invalid vertex's colour
  };
  // A coordinate as the float the cloud stores (NaN stays NaN: a missing point).
  auto coordinate = [&](int i, std::size_t k) {
    const std::optional<float> c = floatOf(v[i]);
    if (!c) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", v[i]);
      bad(path, "vertex " + std::to_string(k) + ": " + props[i].name + " = " + value + " is beyond the range of a float");
    }
    return *c;
  };
  std::vector<unsigned char> buf(record);
  for (std::size_t k = 0; k < n; ++k) {
    if (format == "ascii") {
      if (!std::getline(in, line)) bad(path, "truncated: " + std::to_string(k) + " of " + std::to_string(n) + " vertices");
      const char* s = line.c_str();
      for (auto& x : v) {
        char* end = nullptr;
        x = std::strtod(s, &end);
        if (end == s) bad(path, "vertex " + std::to_string(k) + " has too few numbers");
        s = end;
      }
    } else {
      in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(record));
      if (!in) bad(path, "truncated: " + std::to_string(k) + " of " + std::to_string(n) + " vertices");
      std::size_t off = 0;
      for (std::size_t i = 0; i < props.size(); ++i) {
        v[i] = binaryValue(buf.data() + off, props[i]);
        off += static_cast<std::size_t>(props[i].size);
      }
    }
    cloud.points[k] = Eigen::Vector3f(coordinate(ix, k), coordinate(iy, k), coordinate(iz, k));
    if (colour) cloud.colors[k] = Rgb{channel(ir), channel(ig), channel(ib)};
  }
  return cloud;
}

}  // namespace seamline::detail
