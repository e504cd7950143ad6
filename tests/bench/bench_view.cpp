// The workbench's speed where the operator feels it (issue 8), under xvfb-run
// on Mesa's software renderer. Asserts nothing; prints:
//  - frames per second while the camera orbits, drawing the level-of-detail
//    subset (as while the operator drags) and the whole cloud (as once it stops),
//    for 307 k and 1.3 M points;
//  - an orbit's first frame, and the time from the last move to full density;
//  - the longest gap between ticks of a 10 ms UI timer while a detection runs
//    on 1.3 M points off the UI thread, and the one full render after it;
//  - the engine time of a re-run from the lines stage after a parameter change
//    on 307 k points, with page faults and allocations.
// Run: xvfb-run -a -s "-screen 0 1600x1000x24" build/bin/bench_view [render|colour|ui|WxH]
// (one part only; WxH: only the orbit, on a cloud of that size, without the plain VTK reference)
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QTimer>

#include <sys/resource.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "app/main_window.h"
#include "app/panels/colour_panel.h"
#include "app/panels/range_slider.h"
#include "app/session.h"
#include "app/tools/colour_seam_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "edges/edge_pipeline.h"
#include "edit/line_set.h"
#include "sim/simulator.h"

// Every allocation of the process is counted (the benchmark's own are few).
namespace {
std::atomic<long long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace seamline;
using namespace seamline::app;

long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

struct Counters {
  long faults = minorFaults();
  long long allocations = g_allocations.load();
  void print() const {
    std::printf("(%ld minor page faults, %lld allocations)", minorFaults() - faults,
                g_allocations.load() - allocations);
  }
};

PointCloud scene(int width, int height) {
  SimParams sp;
  sp.width = width;
  sp.height = height;
  sp.seed = 7;
  return sim::simulate("tjoint", sp).cloud;
}

// Frames per second over about `seconds` of a camera turning 2 degrees a frame.
double orbit(SceneView& view, bool lod, double seconds) {
  vtkRenderWindow* window = view.vtkWidget()->renderWindow();
  vtkCamera* camera = window->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  view.setInteracting(lod);
  if (!lod) view.cloudActor()->setLod(false);
  for (int i = 0; i < 3; ++i) {  // warm up: buffers uploaded, the subset's size settled
    camera->Azimuth(2);
    window->Render();
  }
  QElapsedTimer clock;
  clock.start();
  int frames = 0;
  while (clock.elapsed() < seconds * 1000 || frames < 3) {
    camera->Azimuth(2);
    window->Render();
    ++frames;
  }
  view.setInteracting(false);
  return frames * 1000.0 / static_cast<double>(clock.elapsed());
}

// The ends of an orbit, as the operator feels them (medians of 5): the first
// frame after the camera starts to move (the subset's), and how long after the
// last move the view is at full density again (the wait, then the full frame).
struct OrbitEnds {
  double first_ms = 0, full_ms = 0;
  double longest_ms = 0;  // the longest turn of the event loop on the way to full density
  int renders = 0;        // the renders the whole cloud took at rest
};

OrbitEnds orbitEnds(SceneView& view) {
  vtkRenderWindow* window = view.vtkWidget()->renderWindow();
  vtkCamera* camera = window->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  std::vector<double> first, full, longest;
  auto ms = [](const QElapsedTimer& c) { return static_cast<double>(c.nsecsElapsed()) / 1e6; };
  for (int k = 0; k < 5; ++k) {
    QElapsedTimer clock;
    clock.start();
    view.setInteracting(true);
    camera->Azimuth(2);
    window->Render();
    first.push_back(ms(clock));
    for (int i = 0; i < 5; ++i) {
      camera->Azimuth(2);
      window->Render();
    }
    view.setInteracting(false);
    clock.restart();
    double worst = 0;
    while (!view.wholeCloudShown()) {
      QElapsedTimer turn;
      turn.start();
      QApplication::processEvents(QEventLoop::AllEvents, 2);
      worst = std::max(worst, ms(turn));
    }
    full.push_back(ms(clock));
    longest.push_back(worst);
  }
  std::sort(first.begin(), first.end());
  std::sort(full.begin(), full.end());
  std::sort(longest.begin(), longest.end());
  return {first[2], full[2], longest[2], view.lastRestRenders()};
}

// The reference: the same points in a plain VTK window with VTK's defaults
// (what a first implementation draws), every frame with every point.
double plainVtkFps(const PointCloud& cloud, double seconds) {
  QVTKOpenGLNativeWidget widget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  widget.setRenderWindow(window);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  widget.resize(1280, 800);
  widget.show();
  QApplication::processEvents();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  for (const auto& p : cloud.points)
    if (isFinite(p)) {
      const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
      verts->InsertNextCell(1, &id);
    }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(2);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  window->Render();
  QElapsedTimer clock;
  clock.start();
  int frames = 0;
  while (clock.elapsed() < seconds * 1000 || frames < 3) {
    renderer->GetActiveCamera()->Azimuth(2);
    window->Render();
    ++frames;
  }
  return frames * 1000.0 / static_cast<double>(clock.elapsed());
}

// reference: also time plain VTK on the same cloud (left out for 10 M points,
// where VTK's defaults would need gigabytes more and minutes a frame).
// Until no job runs and no re-run waits (events handled meanwhile: the jobs'
// completions come through the event loop).
void waitIdle(MainWindow& window) {
  while (!window.workbench()->idle()) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

void renderingSpeed(int width, int height, bool reference = true) {
  Session session;
  SceneView view(&session);
  view.resize(1280, 800);
  view.show();
  QApplication::processEvents();
  auto cloud = std::make_shared<PointCloud>(scene(width, height));
  session.setClouds({}, cloud);
  Detection d;
  d.result = std::make_shared<edges::EdgeResult>(edges::runEdgePipeline(*cloud, d.config.edges));
  d.lines = edit::LineSet::fromDetection(*d.result, {});
  session.openDetection(d);
  view.renderFull();
  const double lodFps = orbit(view, true, 3.0);
  const std::size_t lodPoints = view.cloudActor()->lodCount();
  const double fullFps = orbit(view, false, 4.0);
  const OrbitEnds ends = orbitEnds(view);
  std::printf(
      "  %zu points: an orbit's first frame %.0f ms (the issue's bound 50), full density %.0f ms after the last "
      "move (bound 300), in %d renders, the longest wait for input on the way %.0f ms; a full frame %.0f ms\n",
      view.cloudActor()->pointCount(), ends.first_ms, ends.full_ms, ends.renders, ends.longest_ms, 1000.0 / fullFps);
  if (!reference) {
    std::printf(
        "  %zu points in the view (1280x800): moving %.1f frames/s with a %zu-point subset; "
        "at rest %.2f frames/s with every point (%.0f ms a frame)\n",
        view.cloudActor()->pointCount(), lodFps, lodPoints, fullFps, 1000.0 / fullFps);
    return;
  }
  const double plainFps = plainVtkFps(*cloud, 3.0);
  std::printf(
      "  %zu points in the view (1280x800): moving %.1f frames/s with a %zu-point subset; "
      "at rest %.2f frames/s with every point (%.0f ms a frame); plain VTK with its defaults %.2f frames/s: "
      "moving %.1fx, at rest %.1fx that\n",
      view.cloudActor()->pointCount(), lodFps, lodPoints, fullFps, 1000.0 / fullFps, plainFps, lodFps / plainFps,
      fullFps / plainFps);
}

void uiDuringDetection() {
  MainWindow window;
  window.resize(1500, 920);
  window.show();
  QApplication::processEvents();
  Session* s = window.workbench()->session();
  s->setClouds({}, std::make_shared<PointCloud>(scene(1280, 1024)));
  window.view()->renderFull();
  QApplication::processEvents();

  QElapsedTimer clock;
  qint64 last = -1, worst = 0;
  int ticks = 0;
  bool running = false;
  QTimer tick;
  tick.setInterval(10);
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    if (running && last >= 0) worst = std::max(worst, now - last);
    last = now;
    ++ticks;
  });
  double jobMs = 0;
  QObject::connect(window.workbench()->jobs(), &JobGate::started, [&] {
    running = true;
    last = clock.elapsed();
    ticks = 0;
  });
  QObject::connect(window.workbench()->jobs(), &JobGate::finished, [&](JobKind, const QString&, const JobOutcome& o) {
    running = false;
    jobMs = o.ms;
  });
  clock.start();
  tick.start();
  const Counters c;
  window.workbench()->detection()->detect();
  waitIdle(window);
  tick.stop();
  const int runTicks = ticks;
  QElapsedTimer render;
  render.start();
  window.view()->renderFull();
  std::printf(
      "  detection on %zu points: %.0f ms off the UI thread; longest gap between 10 ms UI ticks meanwhile "
      "%lld ms over %d ticks ",
      s->cloud()->size(), jobMs, static_cast<long long>(worst), runTicks);
  c.print();
  std::printf("; then one full render of the result %lld ms\n", static_cast<long long>(render.elapsed()));
}

void rerunFromLines() {
  const PointCloud cloud = scene(640, 480);
  const EdgeConfig config;
  const edges::EdgeResult base = edges::runEdgePipeline(cloud, config);
  EdgeConfig changed = config;
  changed.lines.min_length = 0.03;
  std::vector<double> times;
  const Counters c;
  const int repeats = 30;
  for (int i = 0; i < repeats; ++i) {
    QElapsedTimer t;
    t.start();
    edges::EdgeResult next = base;  // what the workbench does: a copy sharing the big stages
    edges::rerunEdgePipeline(cloud, (i % 2) ? config : changed, EdgeStage::Lines, next);
    times.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
  }
  std::sort(times.begin(), times.end());
  std::printf("  re-run from the lines stage on %zu points: median %.2f ms, min %.2f ms of %d runs ", cloud.size(),
              times[times.size() / 2], times.front(), repeats);
  c.print();
  std::printf(" per %d runs\n", repeats);

  // The same through the workbench: a parameter edit, its pause, the job, the log.
  MainWindow window;
  window.show();
  window.workbench()->detection()->setRerunDelay(0);
  Session* s = window.workbench()->session();
  s->setClouds({}, std::make_shared<PointCloud>(cloud));
  window.workbench()->detection()->detect();
  waitIdle(window);
  Config edited = s->config();
  edited.edges.lines.min_length = 0.03;
  window.workbench()->detection()->requestConfig(edited);
  waitIdle(window);
  std::printf("  the same from the parameters panel: %.2f ms of engine time (shown in the log dock)\n",
              window.workbench()->detection()->lastEngineMs());
}

// The colour tool's live mask: the hue handle dragged across its groove on a
// 640x480 marked capture, each move a new mask in the view (its subset while
// the handle is held) and in the 2D image. The reference: one update the plain
// way, a mask and a render of every point.
void maskUpdates() {
  MainWindow window;
  window.resize(1500, 920);
  window.show();
  QApplication::processEvents();
  SimParams sp;
  sp.sensor = SensorKind::D435;
  sp.width = 640;
  sp.height = 480;
  sp.distance = 0.4;
  sp.marker = MarkerColour::Green;
  sp.seed = 7;
  auto cloud = std::make_shared<PointCloud>(sim::simulate("usweep", sp).cloud);
  window.workbench()->session()->setClouds({}, cloud);
  window.findChild<QAction*>("actionColourSeam")->setChecked(true);
  QApplication::processEvents();
  window.view()->renderFull();
  RangeSlider* hue = window.colourPanel()->slider(Channel::Hue);
  ColourSeamTool* tool = window.colourTool();
  // The reference: recompute and draw every point once.
  QElapsedTimer clock;
  clock.start();
  tool->preview();
  window.view()->renderFull();
  const double plainMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;

  const int y = hue->height() / 2 + 6;
  const Counters counters;
  QMouseEvent press(QEvent::MouseButtonPress, QPoint(hue->positionOf(hue->low()), y), Qt::LeftButton, Qt::LeftButton,
                    Qt::NoModifier);
  QApplication::sendEvent(hue, &press);
  int updates = 0;
  double previewMs = 0;
  clock.restart();
  for (int v = 0; clock.elapsed() < 4000 || updates < 10; v = (v + 3) % 170) {
    QMouseEvent move(QEvent::MouseMove, QPoint(hue->positionOf(v), y), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(hue, &move);
    QApplication::processEvents();  // the view's render timer fires here
    previewMs += tool->lastPreviewMs();
    ++updates;
  }
  const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
  QMouseEvent release(QEvent::MouseButtonRelease, QPoint(hue->positionOf(30), y), Qt::LeftButton, Qt::NoButton,
                      Qt::NoModifier);
  QApplication::sendEvent(hue, &release);
  std::printf(
      "  colour mask on %zu points (640x480) while the hue handle moves: %.1f updates/s (mask, colours and "
      "image %.1f ms, the rest the subset's render); one update the plain way (every point drawn) %.0f ms = "
      "%.1f updates/s: %.1fx that ",
      cloud->size(), updates / seconds, previewMs / updates, plainMs, 1000.0 / plainMs,
      (updates / seconds) / (1000.0 / plainMs));
  counters.print();
  std::printf(" for %d updates\n", updates);
  window.workbench()->session()->markSaved();
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  std::printf("bench_view: Mesa software rendering under Xvfb; times on this machine only.\n");
  // An argument picks one part: "render", "colour", "ui", or WxH: the orbit alone on a
  // WxH cloud (4000x2500: ten million points).
  const std::string only = argc > 1 ? argv[1] : "";
  int w = 0, h = 0;
  if (argc == 2 && std::sscanf(argv[1], "%dx%d", &w, &h) == 2 && w > 0 && h > 0) {
    std::printf("Rendering while the camera orbits:\n");
    renderingSpeed(w, h, false);
    return 0;
  }
  if (only.empty() || only == "render") {
    std::printf("Rendering while the camera orbits:\n");
    renderingSpeed(640, 480);
    renderingSpeed(1280, 1024);
  }
  if (only.empty() || only == "colour") {
    std::printf("The colour tool:\n");
    maskUpdates();
  }
  if (only.empty() || only == "ui") {
    std::printf("The UI thread while the engine works:\n");
    uiDuringDetection();
    rerunFromLines();
  }
  return 0;
}
