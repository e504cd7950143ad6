// Fuzz target: the path file reader (extract-seam's output, poses' input).
#include "core/errors.h"
#include "fuzz/fuzz_support.h"
#include "seam/path_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const seamline::seam::PathFile file = seamline::seam::parsePathFile(seamline::fuzz::text(data, size), "fuzz.txt");
    (void)seamline::seam::formatPathFile(file.points, nullptr);
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
