#include "support/oni_writer.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace seamline::test {

namespace {

// The record layout of OpenNI's file format 1.0.1.0 (OpenNI2's OniFile
// DataRecords): a 24-byte file header, then records of a 28-byte header (magic,
// type, node id, size of header and fields, size of the payload, position of the
// record this one undoes), their fields and a payload. Little-endian throughout.
constexpr std::uint32_t kRecordMagic = 0x0052494E;  // "NIR\0"
constexpr std::uint32_t kRecordHeaderSize = 28;
enum RecordType : std::uint32_t {
  kIntProperty = 0x03,
  kGeneralProperty = 0x06,
  kDataBegin = 0x08,
  kStateReady = 0x09,
  kNewData = 0x0A,
  kEnd = 0x0B,
  kNodeAdded = 0x0D,
};
constexpr std::uint32_t kNodeTypeDepth = 2, kNodeTypeImage = 3;  // OpenNI's XnProductionNodeType
constexpr std::uint32_t kXnGray16 = 4, kXnRgb24 = 1;             // XnPixelFormat
constexpr std::uint32_t kOniDepth1mm = 100, kOniRgb888 = 200;    // OniPixelFormat
constexpr std::uint32_t kCodecUncompressed = 'N' | 'O' << 8 | 'N' << 16 | 'E' << 24;

class Bytes {
 public:
  template <typename T> Bytes& put(T v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T); ++i) b_.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
    return *this;
  }
  Bytes& putString(const std::string& s) {  // length with the terminating NUL, then the bytes
    put(static_cast<std::uint32_t>(s.size() + 1));
    b_.insert(b_.end(), s.begin(), s.end());
    b_.push_back(0);
    return *this;
  }
  Bytes& putBytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    b_.insert(b_.end(), c, c + n);
    return *this;
  }
  const std::vector<std::uint8_t>& data() const { return b_; }

 private:
  std::vector<std::uint8_t> b_;
};

class OniFile {
 public:
  explicit OniFile(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw std::runtime_error("cannot write the .oni file '" + path + "'");
  }
  void header(std::uint64_t maxTimestamp, std::uint32_t maxNodeId) {
    Bytes h;
    h.putBytes("NI10", 4).put<std::uint8_t>(1).put<std::uint8_t>(0).put<std::uint16_t>(1).put<std::uint32_t>(0);
    h.put(maxTimestamp).put(maxNodeId);
    write(h);
  }
  void record(RecordType type, std::uint32_t node, const Bytes& fields = {}, const void* payload = nullptr,
              std::size_t payloadSize = 0) {
    Bytes r;
    r.put(kRecordMagic).put<std::uint32_t>(type).put(node);
    r.put(static_cast<std::uint32_t>(kRecordHeaderSize + fields.data().size()));
    r.put(static_cast<std::uint32_t>(payloadSize)).put<std::uint64_t>(0);  // 0: undoes no record
    r.putBytes(fields.data().data(), fields.data().size()).putBytes(payload, payloadSize);
    write(r);
  }
  void intProperty(std::uint32_t node, const std::string& name, std::uint64_t value) {
    Bytes f;
    f.putString(name).put<std::uint32_t>(8).put(value);
    record(kIntProperty, node, f);
  }
  void generalProperty(std::uint32_t node, const std::string& name, const Bytes& value) {
    Bytes f;
    f.putString(name).put(static_cast<std::uint32_t>(value.data().size()));
    f.putBytes(value.data().data(), value.data().size());
    record(kGeneralProperty, node, f);
  }
  void close() {
    out_.close();
    if (!out_) throw std::runtime_error("writing the .oni file '" + path_ + "' failed");
  }

 private:
  void write(const Bytes& b) {
    out_.write(reinterpret_cast<const char*>(b.data().data()), static_cast<std::streamsize>(b.data().size()));
  }
  std::string path_;
  std::ofstream out_;
};

std::size_t frameCount(const OniStreamData& s) {
  return s.kind == OniStreamData::Kind::Depth ? s.depthFrames.size() : s.colorFrames.size();
}

void check(const OniStreamData& s) {
  const std::size_t pixels = static_cast<std::size_t>(s.width) * s.height;
  const bool depth = s.kind == OniStreamData::Kind::Depth;
  if (s.width <= 0 || s.height <= 0 || frameCount(s) == 0 || s.timestampsUs.size() != frameCount(s))
    throw std::runtime_error("an .oni stream needs a size, frames and one timestamp per frame");
  for (const auto& f : s.depthFrames)
    if (!depth || f.size() != pixels) throw std::runtime_error("a depth frame of the wrong size");
  for (const auto& f : s.colorFrames)
    if (depth || f.size() != 3 * pixels) throw std::runtime_error("a colour frame of the wrong size");
}

// The node's description, as OpenNI2's Recorder writes it for a stream it attaches.
void describeNode(OniFile& file, std::uint32_t node, const OniStreamData& s) {
  const bool depth = s.kind == OniStreamData::Kind::Depth;
  const std::uint32_t frames = static_cast<std::uint32_t>(frameCount(s));
  Bytes added;
  added.putString(depth ? "Depth" : "Image").put(depth ? kNodeTypeDepth : kNodeTypeImage).put(kCodecUncompressed);
  added.put(frames).put(s.timestampsUs.front()).put(s.timestampsUs.back()).put<std::uint64_t>(0);  // no seek table
  file.record(kNodeAdded, node, added);
  file.intProperty(node, "oniRequiredFrameSize", static_cast<std::uint64_t>(s.width) * s.height * (depth ? 2 : 3));
  file.intProperty(node, "xnIsGenerating", 1);
  if (depth) file.intProperty(node, "xnDeviceMaxDepth", 10000);
  // The resolution before the pixel format: the player sets the format into the
  // video mode the resolution made.
  Bytes mode;
  mode.put<std::uint32_t>(s.width).put<std::uint32_t>(s.height).put<std::uint32_t>(s.fps);
  file.generalProperty(node, "xnMapOutputMode", mode);
  file.intProperty(node, "xnPixelFormat", depth ? kXnGray16 : kXnRgb24);
  file.intProperty(node, "oniPixelFormat", depth ? kOniDepth1mm : kOniRgb888);
  if (s.hfov > 0 && s.vfov > 0) file.generalProperty(node, "xnFOV", Bytes().put(s.hfov).put(s.vfov));
  if (s.croppingProperty) {  // XnCropping {bEnabled, x, y, width, height}: off
    Bytes crop;
    crop.put<std::uint32_t>(0).put<std::uint16_t>(0).put<std::uint16_t>(0).put<std::uint16_t>(0).put<std::uint16_t>(0);
    file.generalProperty(node, "xnCropping", crop);
  }
  file.record(kStateReady, node);
}

}  // namespace

void writeOni(const std::string& path, const std::vector<OniStreamData>& streams) {
  if (streams.empty()) throw std::runtime_error("an .oni recording needs a stream");
  std::uint64_t maxTimestamp = 0;
  std::size_t maxFrames = 0;
  for (const auto& s : streams) {
    check(s);
    maxTimestamp = std::max(maxTimestamp, s.timestampsUs.back());
    maxFrames = std::max(maxFrames, frameCount(s));
  }
  OniFile file(path);
  file.header(maxTimestamp, static_cast<std::uint32_t>(streams.size()));
  // Every node is described before the first data-begin: the player reads the
  // file up to there when it opens, and only nodes read by then become streams.
  for (std::size_t i = 0; i < streams.size(); ++i) describeNode(file, static_cast<std::uint32_t>(i + 1), streams[i]);
  for (std::size_t i = 0; i < streams.size(); ++i)
    file.record(kDataBegin, static_cast<std::uint32_t>(i + 1),
                Bytes().put(static_cast<std::uint32_t>(frameCount(streams[i]))).put(streams[i].timestampsUs.back()));
  for (std::size_t k = 0; k < maxFrames; ++k)
    for (std::size_t i = 0; i < streams.size(); ++i) {
      const OniStreamData& s = streams[i];
      if (k >= frameCount(s)) continue;
      Bytes fields;
      fields.put(s.timestampsUs[k]).put(static_cast<std::uint32_t>(k + 1));  // frames count from 1
      const bool depth = s.kind == OniStreamData::Kind::Depth;
      const void* data = depth ? static_cast<const void*>(s.depthFrames[k].data()) : s.colorFrames[k].data();
      const std::size_t bytes = depth ? s.depthFrames[k].size() * 2 : s.colorFrames[k].size();
      file.record(kNewData, static_cast<std::uint32_t>(i + 1), fields, data, bytes);
    }
  file.record(kEnd, 0);
  file.close();
}

}  // namespace seamline::test
