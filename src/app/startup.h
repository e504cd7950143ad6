#pragma once
// What the command line asked for, in order: config, open, detect, extract the
// colour seam, and for
// --screenshot a grab of the window once everything finished, then exit.
#include <QObject>

#include "app/app_options.h"

namespace seamline::app {

class MainWindow;

class Startup : public QObject {
  Q_OBJECT
 public:
  Startup(MainWindow* window, AppOptions options, QObject* parent = nullptr);
  // Starts the sequence; with --screenshot the application exits at its end.
  void run();

 private:
  void afterOpen(bool ok);
  void afterDetect(bool ok);
  void finish(bool ok, const QString& error = QString());

  MainWindow* window_;
  AppOptions options_;
  bool finished_ = false;
  QMetaObject::Connection opened_, detected_, seam_;
};

}  // namespace seamline::app
