#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/binary_value.h"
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
      {"char", {1, 'i'}},  {"int8", {1, 'i'}},    {"uchar", {1, 'u'}},  {"uint8", {1, 'u'}},
      {"short", {2, 'i'}}, {"int16", {2, 'i'}},   {"ushort", {2, 'u'}}, {"uint16", {2, 'u'}},
      {"int", {4, 'i'}},   {"int32", {4, 'i'}},   {"uint", {4, 'u'}},   {"uint32", {4, 'u'}},
      {"float", {4, 'f'}}, {"float32", {4, 'f'}}, {"double", {8, 'f'}}, {"float64", {8, 'f'}}};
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
    case 1: return p.kind == 'i' ? loadAs<std::int8_t>(b) : loadAs<std::uint8_t>(b);
    case 2: return p.kind == 'i' ? loadAs<std::int16_t>(b) : loadAs<std::uint16_t>(b);
    case 4:
      if (p.kind == 'f') return loadAs<float>(b);
      return p.kind == 'i' ? loadAs<std::int32_t>(b) : loadAs<std::uint32_t>(b);
    default: return loadAs<double>(b);
  }
}

// The header: the body's format and the vertex element's count and properties.
struct PlyHeader {
  std::string format;  // ascii or binary_little_endian once checked
  long long vertices = -1;
  std::vector<Property> props;
};

// Which properties hold a vertex's position and colour (indices into props).
struct VertexColumns {
  int x = -1, y = -1, z = -1;
  int red = -1, green = -1, blue = -1;
  bool colour = false;
};

// One header line "element NAME COUNT"; inVertex says whether properties follow for the vertex.
void readElement(std::istringstream& ls, PlyHeader& h, bool& inVertex, bool& sawOtherFirst, const std::string& path) {
  std::string name, countText;
  ls >> name >> countText;
  char* end = nullptr;
  errno = 0;
  const long long count = std::strtoll(countText.c_str(), &end, 10);
  if (name == "vertex") {
    if (h.vertices >= 0) bad(path, "two vertex elements");
    if (countText.empty() || *end != '\0' || errno != 0 || count < 0)
      bad(path, "vertex count '" + countText + "' is not a whole number");
    if (count > (1LL << 31)) bad(path, "more than 2^31 vertices");
    h.vertices = count;
    inVertex = true;
  } else {
    if (h.vertices < 0) sawOtherFirst = true;
    inVertex = false;
  }
}

// Reads the header after the magic line, up to end_header, and checks it.
PlyHeader readHeader(std::istream& in, const std::string& path) {
  PlyHeader h;
  std::string line;
  bool inVertex = false, sawOtherFirst = false;
  int lines = 0;
  while (std::getline(in, line)) {
    if (++lines > 200) bad(path, "no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "end_header") break;
    if (key == "format")
      ls >> h.format;
    else if (key == "element")
      readElement(ls, h, inVertex, sawOtherFirst, path);
    else if (key == "property" && inVertex) {
      std::string type, name;
      ls >> type;
      if (type == "list") bad(path, "list properties in the vertex element are not supported");
      ls >> name;
      Property p;
      p.name = name;
      if (!typeOf(type, p)) bad(path, "property type '" + type + "'");
      h.props.push_back(p);
    }
  }
  if (line.rfind("end_header", 0) != 0) bad(path, "no end_header");
  if (h.vertices < 0) bad(path, "no vertex element");
  if (sawOtherFirst) bad(path, "the vertex element must come first");
  if (h.format != "ascii" && h.format != "binary_little_endian")
    throw Error("cannot read '" + path + "': PLY format '" + h.format +
                "' is not supported (use ascii or binary_little_endian)");
  return h;
}

VertexColumns findColumns(const std::vector<Property>& props, const std::string& path) {
  auto index = [&](const char* name) {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i].name == name) return static_cast<int>(i);
    return -1;
  };
  VertexColumns c;
  c.x = index("x");
  c.y = index("y");
  c.z = index("z");
  if (c.x < 0 || c.y < 0 || c.z < 0) throw Error("'" + path + "' has no x, y, z vertex properties");
  c.red = index("red");
  c.green = index("green");
  c.blue = index("blue");
  c.colour = c.red >= 0 && c.green >= 0 && c.blue >= 0;
  return c;
}

// Nothing is allocated for the points before the file is known to hold them.
void checkBodySize(std::istream& in, const PlyHeader& h, std::size_t record, const std::string& path) {
  const auto n = static_cast<std::size_t>(h.vertices);
  const auto bodyStart = static_cast<std::size_t>(in.tellg());
  in.seekg(0, std::ios::end);
  const auto fileSize = static_cast<std::size_t>(in.tellg());
  in.seekg(static_cast<std::streamoff>(bodyStart));
  const std::size_t bodyBytes = fileSize > bodyStart ? fileSize - bodyStart : 0;
  const std::size_t least = h.format == "ascii" ? (n > 0 ? n * h.props.size() * 2 - 1 : 0) : n * record;
  if (least > bodyBytes)
    bad(path, "the header claims " + std::to_string(n) + " vertices, which need at least " + std::to_string(least) +
                  " bytes, but the data has " + std::to_string(bodyBytes));
}

// Vertex k's values, one per property, from an ascii line or a binary record of buf's size.
void readVertex(std::istream& in, const PlyHeader& h, std::size_t k, std::vector<unsigned char>& buf,
                std::vector<double>& v, const std::string& path) {
  const std::size_t n = static_cast<std::size_t>(h.vertices);
  if (h.format == "ascii") {
    std::string line;
    if (!std::getline(in, line))
      bad(path, "truncated: " + std::to_string(k) + " of " + std::to_string(n) + " vertices");
    const char* s = line.c_str();
    for (auto& x : v) {
      char* end = nullptr;
      x = std::strtod(s, &end);
      if (end == s) bad(path, "vertex " + std::to_string(k) + " has too few numbers");
      s = end;
    }
  } else {
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    if (!in) bad(path, "truncated: " + std::to_string(k) + " of " + std::to_string(n) + " vertices");
    std::size_t off = 0;
    for (std::size_t i = 0; i < h.props.size(); ++i) {
      v[i] = binaryValue(buf.data() + off, h.props[i]);
      off += static_cast<std::size_t>(h.props[i].size);
    }
  }
}

}  // namespace

PointCloud readPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "': " + std::strerror(errno));
  std::string magic;
  if (!std::getline(in, magic) || magic.substr(0, 3) != "ply") bad(path, "no 'ply' magic line");
  const PlyHeader h = readHeader(in, path);
  const std::vector<Property>& props = h.props;
  const VertexColumns col = findColumns(props, path);

  const auto n = static_cast<std::size_t>(h.vertices);
  std::size_t record = 0;
  for (const auto& p : props) record += static_cast<std::size_t>(p.size);
  checkBodySize(in, h, record, path);

  PointCloud cloud;
  cloud.points.resize(n);
  if (col.colour) cloud.colors.resize(n);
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
      bad(path,
          "vertex " + std::to_string(k) + ": " + props[i].name + " = " + value + " is beyond the range of a float");
    }
    return *c;
  };
  std::vector<unsigned char> buf(record);
  for (std::size_t k = 0; k < n; ++k) {
    readVertex(in, h, k, buf, v, path);
    cloud.points[k] = Eigen::Vector3f(coordinate(col.x, k), coordinate(col.y, k), coordinate(col.z, k));
    if (col.colour) cloud.colors[k] = Rgb{channel(col.red), channel(col.green), channel(col.blue)};
  }
  return cloud;
}

}  // namespace seamline::detail
