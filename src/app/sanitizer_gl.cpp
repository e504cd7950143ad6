#include "app/sanitizer_gl.h"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>

#include <QByteArray>
#include <QList>
#endif

namespace seamline::app {

void keepGlDriverLoadedForLeakChecks() {
#if defined(__SANITIZE_ADDRESS__)
  // Mesa looks in LIBGL_DRIVERS_PATH first, then in Debian's multiarch folder.
  const QByteArray drivers = qEnvironmentVariableIsSet("LIBGL_DRIVERS_PATH") ? qgetenv("LIBGL_DRIVERS_PATH")
                                                                             : QByteArray(SEAMLINE_MESA_DRI_DIR);
  for (const QByteArray& dir : drivers.split(':'))
    if (dlopen((dir + "/swrast_dri.so").constData(), RTLD_LAZY | RTLD_NODELETE) != nullptr) return;
#endif
}

}  // namespace seamline::app
