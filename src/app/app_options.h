#pragma once
// The command line of `seamline` (design doc):
//   seamline [CLOUD...|SESSION.seamline] [--config F] [--detect] [--seam] [--screenshot OUT.png]
//            [--export-program OUT.mod|OUT.script|OUT.csv|OUT.txt]
// plus --help and --version.
#include <QString>
#include <QStringList>

namespace seamline::app {

struct AppOptions {
  QStringList files;       // clouds, or one session
  QString config;          // --config F
  bool detect = false;     // --detect: find the seams once the clouds are loaded
  bool seam = false;       // --seam: extract the colour-marked seam (after --detect, if both)
  QString screenshot;      // --screenshot OUT.png: load, run, render, save a grab of the window, exit
  QString export_program;  // --export-program OUT: load, detect, write the kept seams' program, exit

  // Runs without questions and exits at the end of the sequence.
  bool headless() const { return !screenshot.isEmpty() || !export_program.isEmpty(); }
};

struct ParsedOptions {
  enum class Action { Run, Exit } action = Action::Run;
  int exit_code = 0;  // with Exit: 0 for --help/--version, 2 for a usage error, 1 for an unknown program format
  QString message;    // to print (stdout for 0, stderr otherwise)
  AppOptions options;
};

ParsedOptions parseAppOptions(const QStringList& arguments);

// "seamline 0.1.0 (RealSense: no, Kinect via libfreenect: no)"
QString versionText();

}  // namespace seamline::app
