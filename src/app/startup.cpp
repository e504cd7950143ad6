#include "app/startup.h"

#include <QApplication>
#include <QImage>
#include <QTimer>

#include <cstdio>

#include "app/main_window.h"
#include "app/panels/colour_panel.h"
#include "app/program_export.h"
#include "app/tools/colour_seam_tool.h"
#include "app/tools/document_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/errors.h"
#include "poses/program_files.h"

namespace seamline::app {

Startup::Startup(MainWindow* window, AppOptions options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {}

void Startup::run() {
  Workbench* w = window_->workbench();
  const bool shot = options_.headless();
  window_->setInteractiveErrors(!shot);
  // After a crash, the unsaved work comes first (not in the screenshot mode: no questions there).
  if (!shot && window_->documents()->offerRecovery()) return;
  if (!options_.config.isEmpty() && !w->detection()->loadConfigFile(options_.config)) {
    if (shot) finish(false, window_->lastError());
    return;
  }
  if (options_.files.isEmpty()) {
    if (shot) QTimer::singleShot(0, this, [this] { finish(true); });
    return;
  }
  opened_ = connect(w->documents(), &DocumentJobs::opened, this, &Startup::afterOpen);
  window_->documents()->openPaths(options_.files);
}

void Startup::afterOpen(bool ok) {
  disconnect(opened_);
  Workbench* w = window_->workbench();
  const bool shot = options_.headless();
  if (!ok) {
    if (shot) finish(false, window_->lastError());
    return;
  }
  // A session re-detects on its own; wait for that run as for --detect.
  const bool detecting = options_.detect || w->jobs()->busy();
  if (!detecting) {
    afterDetect(true);
    return;
  }
  detected_ = connect(w->detection(), &DetectionJobs::finished, this, [this](bool done) {
    disconnect(detected_);
    afterDetect(done);
  });
  if (options_.detect && !w->jobs()->busy()) w->detection()->detect();
}

void Startup::afterDetect(bool ok) {
  const bool shot = options_.headless();
  if (!ok) {
    if (shot) finish(false, window_->lastError());
    return;
  }
  if (!options_.seam) {
    if (shot) QTimer::singleShot(0, this, [this] { finish(true); });
    return;
  }
  // The colour tool opens with the config's ranges, so the screenshot shows its mask too.
  window_->colourTool()->activate();
  Workbench* w = window_->workbench();
  seam_ = connect(w->colourSeam(), &ColourSeamJobs::finished, this, [this, shot](bool done) {
    disconnect(seam_);
    if (shot) finish(done, done ? QString() : window_->lastError());
  });
  w->colourSeam()->extract(window_->colourPanel()->params(), window_->colourPanel()->everyBlob());
}

void Startup::finish(bool ok, const QString& error) {
  if (finished_) return;
  finished_ = true;
  // Queued: a failure found before the event loop runs (a session file that
  // does not parse, a bad --config) would otherwise ask a loop not yet started
  // to exit, and the headless run would never end.
  auto exitWith = [](int code) { QTimer::singleShot(0, qApp, [code] { QApplication::exit(code); }); };
  if (!ok) {
    const QString what = !options_.export_program.isEmpty() ? tr("the run failed; no program was written")
                                                            : tr("the run failed; no screenshot");
    std::fprintf(stderr, "seamline: %s\n", qPrintable(error.isEmpty() ? what : error));
    exitWith(1);
    return;
  }
  if (!options_.export_program.isEmpty() && !exportProgram()) {
    exitWith(1);
    return;
  }
  if (!options_.screenshot.isEmpty() && !saveScreenshot()) {
    exitWith(1);
    return;
  }
  exitWith(0);
}

bool Startup::exportProgram() {
  Session* s = window_->workbench()->session();
  ProgramRequest r;
  r.path = options_.export_program;
  r.format = *poses::programFormatFromExtension(r.path.toStdString());  // checked by parseAppOptions
  r.robot_frame = s->calibration().has_value();
  try {
    const ProgramWritten w = writeProgramFile(*s, r);
    for (const auto& warning : w.warnings) std::fprintf(stderr, "seamline: warning: %s\n", warning.c_str());
    std::printf("seamline: %s; wrote %s (%s, frame: %s)\n", w.summary.c_str(), qPrintable(r.path),
                poses::programFormatName(r.format), w.frame.c_str());
    return true;
  } catch (const Error& e) {
    std::fprintf(stderr, "seamline: cannot write the program '%s': %s\n", qPrintable(r.path), e.what());
    return false;
  }
}

bool Startup::saveScreenshot() {
  window_->view()->renderFull();
  const QImage image = window_->grab().toImage();
  if (image.isNull() || !image.save(options_.screenshot)) {
    std::fprintf(stderr, "seamline: cannot write the screenshot '%s'\n", qPrintable(options_.screenshot));
    return false;
  }
  std::printf("seamline: wrote %s (%dx%d)\n", qPrintable(options_.screenshot), image.width(), image.height());
  return true;
}

}  // namespace seamline::app
