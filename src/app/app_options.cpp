#include "app/app_options.h"

#include <QCommandLineParser>
#include <QFileInfo>

#include "core/build_info.h"
#include "poses/program_files.h"

namespace seamline::app {

QString versionText() { return QString::fromStdString(seamline::versionText("seamline")); }

ParsedOptions parseAppOptions(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Seamline: find weld seams in a 3D capture, edit them, export them for the robot.");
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
  const QCommandLineOption program("export-program",
                                   "Load, detect, write the robot program of the kept seams with the session's (or "
                                   "the default) weld settings to OUT and exit (0 on success, 1 when anything failed). "
                                   "The format is OUT's extension: .mod ABB RAPID, .script URScript, .csv CSV, .txt "
                                   "the poses file. The robot frame when a session with a calibration is opened, the "
                                   "sensor frame otherwise.",
                                   "OUT");
  parser.addOptions({help, version, config, detect, seam, screenshot, program});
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
  o.export_program = parser.value(program);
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
  if (o.seam && o.files.isEmpty()) return usage("--seam needs a CLOUD (with colour) to extract the seam from");
  if (o.detect && o.files.isEmpty()) return usage("--detect needs a CLOUD to detect in");
  if (!o.screenshot.isEmpty() && !o.screenshot.endsWith(".png", Qt::CaseInsensitive))
    return usage("--screenshot writes a PNG: give OUT.png");
  if (parser.isSet(program)) {
    if (o.export_program.isEmpty()) return usage("--export-program needs a file name");
    if (!o.detect && sessions == 0)
      return usage("--export-program writes the detected seams: add --detect (a session detects on its own)");
    if (!poses::programFormatFromExtension(o.export_program.toStdString())) {
      usage("cannot tell the program's format from '" + o.export_program +
            "': its extension must be .mod (ABB RAPID), .script (URScript), .csv or .txt (the poses file)");
      out.exit_code = 1;
      return out;
    }
  }
  return out;
}

}  // namespace seamline::app
