#pragma once
// Writes OpenNI's .oni recording format (file format 1.0.1.0, what OpenNI2's
// Recorder writes), uncompressed, so that tests can give Debian's OniFile player
// frames whose every pixel they know. The player, not this writer, is under test:
// it reads the file through libopenni2 exactly as it reads a camera's recording.

#include <cstdint>
#include <string>
#include <vector>

namespace seamline::test {

// One stream of a recording.
struct OniStreamData {
  enum class Kind { Depth, Color };
  Kind kind = Kind::Depth;
  int width = 0, height = 0, fps = 30;
  double hfov = 0, vfov = 0;  // radians; 0 = not recorded
  // The cropping property (recorded disabled). OpenNI2's Recorder writes it only
  // for a stream that has one; Debian's player drops every frame without it.
  bool croppingProperty = true;
  // Per frame: depth in millimetres (row-major, width*height) or RGB888 bytes
  // (width*height*3), and its timestamp in microseconds.
  std::vector<std::vector<std::uint16_t>> depthFrames;
  std::vector<std::vector<std::uint8_t>> colorFrames;
  std::vector<std::uint64_t> timestampsUs;
};

// Writes the streams as nodes 1, 2, ... with their frames interleaved in time
// order (frame i of every stream before frame i+1 of any). Throws
// std::runtime_error when the file cannot be written or a stream is inconsistent.
void writeOni(const std::string& path, const std::vector<OniStreamData>& streams);

}  // namespace seamline::test
