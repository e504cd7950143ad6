#include "app/startup.h"

#include <QApplication>
#include <QImage>
#include <QTimer>

#include <cstdio>

#include "app/main_window.h"
#include "app/view/scene_view.h"
#include "app/panels/colour_panel.h"
#include "app/tools/colour_seam_tool.h"
#include "app/tools/document_tool.h"
#include "app/workbench.h"

namespace seamline::app {

Startup::Startup(MainWindow* window, AppOptions options, QObject* parent)
    : QObject(parent), window_(window), options_(std::move(options)) {}

void Startup::run() {
  Workbench* w = window_->workbench();
  const bool shot = !options_.screenshot.isEmpty();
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
  const bool shot = !options_.screenshot.isEmpty();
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
  const bool shot = !options_.screenshot.isEmpty();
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
  w->colourSeam()->extract(window_->colourPanel()->params());
}

void Startup::finish(bool ok, const QString& error) {
  if (finished_) return;
  finished_ = true;
  if (!ok) {
    std::fprintf(stderr, "seamline: %s\n", qPrintable(error.isEmpty() ? tr("the run failed; no screenshot") : error));
    QApplication::exit(1);
    return;
  }
  window_->view()->renderFull();
  const QImage image = window_->grab().toImage();
  if (image.isNull() || !image.save(options_.screenshot)) {
    std::fprintf(stderr, "seamline: cannot write the screenshot '%s'\n", qPrintable(options_.screenshot));
    QApplication::exit(1);
    return;
  }
  std::printf("seamline: wrote %s (%dx%d)\n", qPrintable(options_.screenshot), image.width(), image.height());
  QApplication::exit(0);
}

}  // namespace seamline::app
