// The backends this build has and the source for a backend's name: apart from
// capture_source.cpp so that a program using one source (the recording fuzzer)
// does not link every backend's library.
#include "capture/capture_source.h"

#include "capture/openni2/openni2_source.h"
#include "capture/playback/recording.h"
#include "capture/sim/sim_source.h"
#include "core/errors.h"

#ifdef SEAMLINE_HAVE_REALSENSE
#include "capture/realsense/realsense_source.h"
#endif
#ifdef SEAMLINE_HAVE_FREENECT
#include "capture/freenect/freenect_source.h"
#endif

namespace seamline::capture {

std::vector<std::string> availableBackends() {
  std::vector<std::string> out{"openni2"};
#ifdef SEAMLINE_HAVE_FREENECT
  out.push_back("freenect");
#endif
#ifdef SEAMLINE_HAVE_REALSENSE
  out.push_back("realsense");
#endif
  out.push_back("sim");
  out.push_back("playback");
  return out;
}

std::unique_ptr<CaptureSource> makeCaptureSource(const std::string& backend, const CaptureOptions& options) {
  if (backend == "openni2") return std::make_unique<OpenNI2Source>();
  if (backend == "sim") return std::make_unique<SimSource>(options.sim);
  if (backend == "playback") return std::make_unique<PlaybackSource>(options.input);
  if (backend == "freenect") {
#ifdef SEAMLINE_HAVE_FREENECT
    return std::make_unique<FreenectSource>();
#else
    throw Error("this build has no Kinect v1 support: install libfreenect-dev and run cmake again");
#endif
  }
  if (backend == "realsense") {
#ifdef SEAMLINE_HAVE_REALSENSE
    return std::make_unique<RealSenseSource>();
#else
    throw Error(
        "this build has no RealSense support: librealsense2 is not packaged in Debian. Install Intel's "
        "librealsense2-dev (see docs/capture.md), then run cmake again; it is found and built automatically");
#endif
  }
  throw Error("unknown capture backend '" + backend + "'; use openni2, freenect, realsense, sim or playback");
}

}  // namespace seamline::capture
