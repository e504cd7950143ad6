// seamline: the workbench (see docs/user-guide.md).
#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>

#include <cstdio>

#include "app/app_options.h"
#include "app/main_window.h"
#include "app/sanitizer_gl.h"
#include "app/startup.h"
#include "core/build_info.h"
#include "core/heap_setup.h"

int main(int argc, char** argv) {
  // As the CLI does: a cloud's first detection and a big file's load are
  // mostly first-touch page faults otherwise. Freed memory then stays with the
  // workbench for the next cloud instead of going back to the system.
  seamline::setUpHeap();
  seamline::app::keepGlDriverLoadedForLeakChecks();  // a no-op outside sanitizer builds
  // Parsed under a QCoreApplication first: --help, --version and usage errors
  // need no display (the parser's texts need an application object).
  seamline::app::ParsedOptions parsed;
  {
    QCoreApplication core(argc, argv);
    QCoreApplication::setApplicationName("seamline");
    parsed = seamline::app::parseAppOptions(QCoreApplication::arguments());
  }
  if (parsed.action == seamline::app::ParsedOptions::Action::Exit) {
    std::fputs(qPrintable(parsed.message), parsed.exit_code == 0 ? stdout : stderr);
    return parsed.exit_code;
  }
  // VTK needs its OpenGL format before the first window exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("Seamline");
  QApplication::setOrganizationName("Seamline");
  QApplication::setApplicationVersion(QString::fromStdString(seamline::buildInfo().version));
  seamline::app::MainWindow window;
  if (!parsed.options.headless()) window.restoreWorkspace();
  window.show();
  seamline::app::Startup startup(&window, parsed.options);
  startup.run();
  return QApplication::exec();
}
