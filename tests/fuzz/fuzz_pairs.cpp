// Fuzz target: the calibration pairs CSV, then what `calibrate` does with it.
#include "calib/horn.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto pairs = seamline::calib::parsePairsCsv(seamline::fuzz::text(data, size), "fuzz.csv");
    // A few hundred pairs are plenty: the fit is not what is fuzzed here.
    if (pairs.size() <= 256) {
      seamline::calib::CalibrationOptions options;
      (void)seamline::calib::calibrate(pairs, options);
    }
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
