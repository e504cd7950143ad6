#pragma once
// What the command line asked for, in order: config, open, detect, extract the
// colour seam, then for --export-program the kept seams' program and for
// --screenshot a grab of the window, and exit.
#include <QObject>

#include "app/app_options.h"

namespace seamline::app {

class MainWindow;

class Startup : public QObject {
  Q_OBJECT
 public:
  Startup(MainWindow* window, AppOptions options, QObject* parent = nullptr);
  // Starts the sequence; headless (--screenshot, --export-program) the application exits at its end.
  void run();

 private:
  void afterOpen(bool ok);
  void afterDetect(bool ok);
  void finish(bool ok, const QString& error = QString());
  bool exportProgram();   // false with the reason on stderr
  bool saveScreenshot();  // false with the reason on stderr

  MainWindow* window_;
  AppOptions options_;
  bool finished_ = false;
  QMetaObject::Connection opened_, detected_, seam_;
};

}  // namespace seamline::app
