#include "app/app_options.h"

#include <QCommandLineParser>
#include <QFileInfo>

namespace seamline::app {

QString versionText() {
  return QString("seamline %1 (RealSense: %2, Kinect via libfreenect: %3)")
      .arg(SEAMLINE_VERSION, SEAMLINE_HAVE_REALSENSE ? "yes" : "no", SEAMLINE_HAVE_FREENECT ? "yes" : "no");
}

ParsedOptions parseAppOptions(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Seamline: find weld seams in a 3D capture, edit them, export them for the robot.");
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  const QCommandLineOption help({"h", "help"}, "Show this help and exit.");
  const QCommandLineOption version("version", "Show the version and the optional features built in, and exit.");
  const QCommandLineOption config("config", "Parameters over config/default.yaml (the CLI's format).", "F");
  const QCommandLineOption detect("detect", "Detect the seams once the clouds are loaded.");
  const QCommandLineOption seam("seam", "Extract the colour-marked seam once the cloud is loaded.");
  const QCommandLineOption screenshot("screenshot",
                                      "Load, run what was asked, render, save a grab of the main window to OUT.png "
                                      "and exit (0 on success, 1 when anything failed).",
                                      "OUT.png");
  parser.addOptions({help, version, config, detect, seam, screenshot});
  parser.addPositionalArgument("files", "Clouds (PCD, PLY, XYZ; several are concatenated) or one session (.seamline).",
                               "[CLOUD...|SESSION.seamline]");
  ParsedOptions out;
  if (!parser.parse(arguments)) {
    out.action = ParsedOptions::Action::Exit;
    out.exit_code = 2;
    out.message = "seamline: " + parser.errorText() + "\n\n" + parser.helpText();
    return out;
  }
  if (parser.isSet(help)) {
    out.action = ParsedOptions::Action::Exit;
    out.message = parser.helpText();
    return out;
  }
  if (parser.isSet(version)) {
    out.action = ParsedOptions::Action::Exit;
    out.message = versionText() + "\n";
    return out;
  }
  AppOptions& o = out.options;
  o.files = parser.positionalArguments();
  o.config = parser.value(config);
  o.detect = parser.isSet(detect);
  o.seam = parser.isSet(seam);
  o.screenshot = parser.value(screenshot);
  auto usage = [&](const QString& m) {
    out.action = ParsedOptions::Action::Exit;
    out.exit_code = 2;
    out.message = "seamline: " + m + "\n";
    return out;
  };
  int sessions = 0;
  for (const auto& f : o.files) sessions += f.endsWith(".seamline");
  if (sessions > 1 || (sessions == 1 && o.files.size() > 1))
    return usage("a session (.seamline) is opened on its own, not with other files");
  if (o.seam && o.files.isEmpty())
    return usage("--seam needs a CLOUD (with colour) to extract the seam from");
  if (o.detect && o.files.isEmpty())
    return usage("--detect needs a CLOUD to detect in");
  if (!o.screenshot.isEmpty() && !o.screenshot.endsWith(".png", Qt::CaseInsensitive))
    return usage("--screenshot writes a PNG: give OUT.png");
  return out;
}

}  // namespace seamline::app
