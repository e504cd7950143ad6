// Fuzz target: the workbench's session file (.seamline, JSON). Qt Core only: no
// QApplication, no display.
#include "app/session_file.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const QString session = QString::fromStdString(seamline::fuzz::scratch().folder() + "/fuzz.seamline");
    const seamline::app::SessionData d = seamline::app::parseSessionJson(seamline::fuzz::text(data, size), session);
    (void)seamline::app::formatSessionJson(d, session);
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
