// Fuzz target: the config YAML (--config, the workbench's Load configuration).
#include "core/config.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    std::vector<std::string> warnings;
    const seamline::Config c =
        seamline::parseConfigText(seamline::fuzz::text(data, size), "fuzz.yaml", seamline::Config{}, &warnings);
    seamline::validateConfig(c);
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
