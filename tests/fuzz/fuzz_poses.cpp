// Fuzz target: the poses file reader.
#include "core/errors.h"
#include "fuzz/fuzz_support.h"
#include "poses/poses_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const seamline::poses::PoseSet poses =
        seamline::poses::parsePosesFile(seamline::fuzz::text(data, size), "fuzz.poses");
    (void)seamline::poses::formatPosesFile(poses);
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
