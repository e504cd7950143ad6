// Fuzz target: the calibration YAML (--calibration, the workbench's Load calibration).
#include "calib/calibration_file.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto c = seamline::calib::parseCalibrationText(seamline::fuzz::text(data, size), "fuzz.yaml");
    (void)seamline::calib::formatCalibrationYaml(c);
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
