#include "capture/capture_source.h"

#include "core/errors.h"

namespace seamline::capture {

std::string formatVideoMode(const VideoMode& m) {
  return std::to_string(m.width) + "x" + std::to_string(m.height) + " at " + std::to_string(m.fps) + " fps";
}

void CaptureSource::setVideoMode(const VideoMode& mode) {
  const std::vector<VideoMode> modes = videoModes();
  if (modes.size() == 1 && modes.front() == mode) return;
  std::string offered;
  for (const auto& m : modes) offered += (offered.empty() ? "" : ", ") + formatVideoMode(m);
  throw Error("the " + backend() + " source has no video mode " + formatVideoMode(mode) + " to choose" +
              (offered.empty() ? std::string() : "; it delivers " + offered));
}

}  // namespace seamline::capture
