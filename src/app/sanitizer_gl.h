#pragma once
// Only for sanitizer builds: LeakSanitizer and Mesa's unloaded GL driver.

namespace seamline::app {

// Under AddressSanitizer, loads Mesa's software driver (swrast_dri.so) before
// Qt does and keeps it loaded until the process ends. Mesa unloads it at exit,
// before LeakSanitizer looks: the blocks its globals point to then look leaked,
// allocated from addresses no longer mapped. Does nothing in other builds.
void keepGlDriverLoadedForLeakChecks();

}  // namespace seamline::app
