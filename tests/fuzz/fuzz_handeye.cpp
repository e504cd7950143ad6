// Fuzz target: the hand-eye readers (docs/file-formats.md) on the same bytes: the
// pose pairs CSV (then what `handeye` does with them), the flange poses CSV, the
// hand-eye YAML and the camera intrinsics YAML.
#include "calib/board_detection.h"
#include "calib/hand_eye.h"
#include "calib/hand_eye_io.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = seamline::fuzz::text(data, size);
  try {
    const auto pairs = seamline::calib::parsePosePairsCsv(text, "fuzz.csv");
    // A few dozen pairs are plenty: the solver is not what is fuzzed here.
    if (pairs.size() <= 64) {
      seamline::calib::HandEyeOptions options;
      options.leave_one_out = false;
      (void)seamline::calib::calibrateHandEye(pairs, options);
    }
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  try {
    (void)seamline::calib::parseFlangePosesCsv(text, "fuzz.csv");
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  try {
    (void)seamline::calib::parseHandEyeText(text, "fuzz.yaml");
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  try {
    (void)seamline::calib::parseIntrinsicsText(text, "fuzz.yaml");
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
