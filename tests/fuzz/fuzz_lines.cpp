// Fuzz target: the lines file reader, then what `poses` does with a lines file.
#include "core/errors.h"
#include "core/lines_file.h"
#include "fuzz/fuzz_support.h"
#include "poses/torch_poses.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const seamline::LinesFile lines = seamline::parseLinesFile(seamline::fuzz::text(data, size), "fuzz.txt");
    (void)seamline::formatLinesFile(lines);
    seamline::poses::posesForLines(lines, seamline::poses::PoseOptions{});
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
