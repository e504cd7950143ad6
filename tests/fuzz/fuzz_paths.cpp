// Fuzz target: the paths file reader (detect-edges --curves, poses' input).
#include "core/errors.h"
#include "fuzz/fuzz_support.h"
#include "seam/paths_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const seamline::seam::PathsFile file = seamline::seam::parsePathsFile(seamline::fuzz::text(data, size), "fuzz.txt");
    (void)seamline::seam::formatPathsFile(file);
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
