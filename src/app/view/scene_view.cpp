#include "app/view/scene_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QRubberBand>
#include <QVBoxLayout>

#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/view/edit_handles.h"
#include "app/view/frame_axes.h"
#include "app/view/interaction_style.h"
#include "app/view/lines_actor.h"
#include "app/view/modes/point_modes.h"
#include "app/view/modes/select_mode.h"
#include "app/view/passthrough_box.h"
#include "app/view/path_actor.h"
#include "app/view/planes_actor.h"
#include "app/view/point_size.h"
#include "app/view/progressive_render.h"
#include "app/view/scale_bar.h"
#include "core/errors.h"
#include "edges/edge_types.h"

namespace seamline::app {

namespace {
// A render of the subset should take about this long (10+ frames a second with
// the interactor's own work); the subset's size follows the measured times.
constexpr double kLodTargetMs = 60;
// Clouds up to this size are always drawn whole.
constexpr std::size_t kAlwaysWhole = 150000;
// Full density this long after the last move (the wait, then the full frame as
// last measured); the wait at least 80 ms, so a pause between wheel steps is no stop.
constexpr double kFullDensityMs = 280;
int settleMs(double full_frame_ms) { return static_cast<int>(std::clamp(kFullDensityMs - full_frame_ms, 80.0, 350.0)); }
}  // namespace

struct SceneView::Vtk {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // The cloud has a renderer of its own, which clears the frame; the scene's
  // (seams, frames, tools' actors) draws over it with its depth, so that the
  // cloud can be drawn in pieces across renders (ProgressiveRender).
  vtkSmartPointer<vtkRenderer> cloudRenderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  // The edit handles and the ring, drawn over the scene: they must stay
  // grabbable when the part stands in front of them.
  vtkSmartPointer<vtkRenderer> overlay = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<InteractionStyle> style = vtkSmartPointer<InteractionStyle>::New();
  std::unique_ptr<ScaleBar> scale;
  vtkSmartPointer<vtkOrientationMarkerWidget> orientation = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  vtkSmartPointer<vtkAxesActor> orientationAxes = vtkSmartPointer<vtkAxesActor>::New();
  std::unique_ptr<FrameAxes> sensorAxes, robotAxes;
  vtkSmartPointer<vtkCallbackCommand> onInteraction = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkSmartPointer<vtkCallbackCommand> onRender = vtkSmartPointer<vtkCallbackCommand>::New();
  QElapsedTimer renderClock;
};

// What the interaction modes may use of the view, and the signals they raise.
class SceneView::Host : public ModeHost {
 public:
  explicit Host(SceneView* view) : v_(view) {}
  Session* session() const override { return v_->session_; }
  ScreenProjection projection() const override { return v_->projection(); }
  double pixelRatio() const override { return v_->widget_->devicePixelRatioF(); }
  int lineAt(const QPoint& pixel) const override { return v_->lineAt(pixel); }
  const edit::LineSet& shownLines() const override { return v_->shownLines(); }
  EditHandles* handles() override { return v_->handles_.get(); }
  CloudActor* cloudActor() override { return v_->cloud_.get(); }
  QRubberBand* band() override { return v_->band_; }
  QWidget* surface() override { return v_->widget_; }
  double tubeRadius() const override { return v_->tubeRadius(); }
  Eigen::Vector3d viewDirection() const override {
    double dop[3];
    v_->vtk_->renderer->GetActiveCamera()->GetDirectionOfProjection(dop);
    return Eigen::Vector3d(dop[0], dop[1], dop[2]).normalized();
  }
  void setInteracting(bool on) override { v_->setInteracting(on); }
  void requestRender() override { v_->requestRender(); }
  void renderNow() override {  // the subset: interacting
    v_->progressive_->abandon();
    v_->vtk_->window->Render();
  }
  std::int64_t pointAt(const QPoint& pixel) const override {
    const auto cloud = v_->session_->cloud();
    if (!cloud) return -1;
    const double ratio = pixelRatio();
    return pickPoint(projection(), *cloud, Eigen::Vector2d(pixel.x() * ratio, pixel.y() * ratio), 4.0 * ratio);
  }
  void status(const QString& text) override { emit v_->statusMessage(text); }
  void pointPicked(const Eigen::Vector3d& p, int plane) override { emit v_->pointPicked(p, plane); }
  void editFinished(const edit::LineEdit& e) override { emit v_->editFinished(e); }
  void lineDrawn(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) override { emit v_->lineDrawn(p0, p1); }
  void toolPointPicked(PickPurpose purpose, std::int64_t index, const Eigen::Vector3d& p,
                       const QPoint& pixel) override {
    emit v_->toolPointPicked(purpose, index, p, pixel);
  }
  void switchTo(std::unique_ptr<InteractionMode> next) override { v_->setMode(std::move(next), true); }
  void finishMode() override { v_->setMode(std::make_unique<SelectMode>(this), false); }
  void click(const QPoint& pixel, bool ctrl) override { v_->mode_->click(pixel, ctrl); }

 private:
  SceneView* v_;
};

SceneView::SceneView(Session* session, QWidget* parent)
    : QWidget(parent), session_(session), widget_(new QVTKOpenGLNativeWidget(this)), vtk_(std::make_unique<Vtk>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(widget_);
  setUpRenderers();
  host_ = std::make_unique<Host>(this);
  mode_host_ = host_.get();
  mode_ = std::make_unique<SelectMode>(mode_host_);
  connectInteraction();
  timeRenders();
  vtk_->scale = std::make_unique<ScaleBar>(vtk_->renderer);
  vtk_->orientation->SetOrientationMarker(vtk_->orientationAxes);
  vtk_->orientation->SetInteractor(vtk_->window->GetInteractor());
  vtk_->orientation->SetDefaultRenderer(vtk_->renderer);
  vtk_->orientation->SetViewport(0.0, 0.0, 0.12, 0.18);
  vtk_->orientation->SetEnabled(1);
  vtk_->orientation->InteractiveOff();
  // The sensor's frame unlabelled: the reset view looks along it, and labels would cover the part.
  vtk_->sensorAxes = std::make_unique<FrameAxes>(vtk_->renderer, "");
  vtk_->robotAxes = std::make_unique<FrameAxes>(vtk_->renderer, "robot");
  cloud_ = std::make_unique<CloudActor>(vtk_->cloudRenderer);
  progressive_ = std::make_unique<ProgressiveRender>(widget_, vtk_->window, vtk_->cloudRenderer, cloud_.get());
  progressive_->finished = [this](double total_ms, double) { settle_render_.setInterval(settleMs(total_ms)); };
  progressive_->gaveUp = [this] { requestRender(); };
  lines_ = std::make_unique<LinesActor>(vtk_->renderer);
  planes_ = std::make_unique<PlanesActor>(vtk_->renderer);
  handles_ = std::make_unique<EditHandles>(vtk_->overlay);
  paths_ = std::make_unique<PathActor>(vtk_->renderer);
  box_ = std::make_unique<PassThroughBox>(vtk_->window->GetInteractor(), vtk_->renderer);
  box_->onChanged = [this](const Eigen::AlignedBox3d& b) { emit passThroughBoxChanged(b); };

  lod_render_.setSingleShot(true);
  lod_render_.setInterval(0);
  connect(&lod_render_, &QTimer::timeout, this, [this] { renderNow(cloud_->pointCount() > kAlwaysWhole); });
  settle_render_.setSingleShot(true);
  settle_render_.setInterval(settleMs(0));
  connect(&settle_render_, &QTimer::timeout, this, [this] {
    if (!interacting_) renderAtRest();
  });
  connect(session_, &Session::cloudChanged, this, &SceneView::rebuildCloud);
  connect(session_, &Session::detectionChanged, this, &SceneView::rebuildDetection);
  connect(session_, &Session::linesChanged, this, &SceneView::rebuildLines);
  connect(session_, &Session::selectionChanged, this, &SceneView::rebuildLines);
  connect(session_, &Session::previewChanged, this, &SceneView::rebuildLines);
  connect(session_, &Session::calibrationChanged, this, &SceneView::rebuildFrames);
  connect(session_, &Session::pathsChanged, this, &SceneView::rebuildPaths);
  connect(session_, &Session::pathSelectionChanged, this, &SceneView::rebuildPaths);
  setMinimumSize(320, 240);
}

void SceneView::setUpRenderers() {
  // Multisampling costs Mesa's software renderer more than the points themselves.
  vtk_->window->SetMultiSamples(0);
  widget_->setRenderWindow(vtk_->window);
  vtk_->window->SetNumberOfLayers(2);
  // Both in layer 0, the cloud's first; the scene's takes the mouse (the
  // interactor moves the camera they share).
  vtk_->window->AddRenderer(vtk_->cloudRenderer);
  vtk_->window->AddRenderer(vtk_->renderer);
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  vtk_->cloudRenderer->SetActiveCamera(camera);
  vtk_->cloudRenderer->InteractiveOff();
  vtk_->renderer->EraseOff();
  vtk_->overlay->SetLayer(1);
  vtk_->overlay->SetActiveCamera(camera);
  vtk_->overlay->InteractiveOff();
  vtk_->window->AddRenderer(vtk_->overlay);
  vtk_->cloudRenderer->GradientBackgroundOn();
  vtk_->cloudRenderer->SetBackground(0.20, 0.21, 0.24);
  vtk_->cloudRenderer->SetBackground2(0.45, 0.48, 0.53);
}

// The mouse through the interactor style to the active mode, and the subset
// drawn while the camera moves, the whole cloud once it stops.
void SceneView::connectInteraction() {
  vtkRenderWindowInteractor* interactor = vtk_->window->GetInteractor();
  interactor->SetInteractorStyle(vtk_->style);
  vtk_->style->onClick = [this](const MouseState& m) {
    const double ratio = widget_->devicePixelRatioF();
    clickAt(QPoint(static_cast<int>(m.x / ratio), static_cast<int>(m.y / ratio)), m.ctrl);
  };
  vtk_->style->onPress = [this](const MouseState& m) { return press(m); };
  vtk_->style->onDrag = [this](const MouseState& m) { drag(m); };
  vtk_->style->onRelease = [this](const MouseState& m) { release(m); };
  vtk_->style->onHover = [this](const MouseState& m) { hover(m); };
  widget_->installEventFilter(this);
  // On the view, over the GL widget: it must move while the GL widget's updates are held.
  band_ = new QRubberBand(QRubberBand::Rectangle, this);
  vtk_->onInteraction->SetClientData(this);
  vtk_->onInteraction->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    static_cast<SceneView*>(self)->setInteracting(event == vtkCommand::StartInteractionEvent);
  });
  vtk_->style->AddObserver(vtkCommand::StartInteractionEvent, vtk_->onInteraction);
  vtk_->style->AddObserver(vtkCommand::EndInteractionEvent, vtk_->onInteraction);
}

// Every render is timed, the interactor's own during a drag included, and the
// subset adapts to the machine.
void SceneView::timeRenders() {
  vtk_->onRender->SetClientData(this);
  vtk_->onRender->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    auto* view = static_cast<SceneView*>(self);
    if (event == vtkCommand::StartEvent) {
      view->vtk_->renderClock.start();
      // Not while pieces accumulate: their depths must compare across renders.
      // Someone else's render (a VTK widget's drag) gets the subset, and the settle.
      if (view->progressive_ && view->progressive_->renderStarting()) view->showSubsetThenSettle();
      if (view->progressive_ && !view->progressive_->active()) view->resetClipping();
      view->vtk_->scale->update();
      view->updatePointSize();
      double dop[3];
      view->vtk_->renderer->GetActiveCamera()->GetDirectionOfProjection(dop);
      view->handles_->orientRing(Eigen::Vector3d(dop[0], dop[1], dop[2]));
      return;
    }
    view->last_render_ms_ = static_cast<double>(view->vtk_->renderClock.nsecsElapsed()) / 1e6;
    if (!view->progressive_ || view->progressive_->active()) return;  // a piece: timed as a whole
    view->progressive_->renderEnded();
    if (view->cloud_ && !view->cloud_->lod()) view->settle_render_.setInterval(settleMs(view->last_render_ms_));
    if (view->cloud_ && view->cloud_->lod() && view->last_render_ms_ > 0) {
      // Adapt the subset to the machine: proportional, with a damped step.
      const double factor = std::clamp(kLodTargetMs / view->last_render_ms_, 0.5, 2.0);
      view->cloud_->setLodCount(static_cast<std::size_t>(view->cloud_->lodCount() * std::sqrt(factor)));
    }
  });
  vtk_->window->AddObserver(vtkCommand::StartEvent, vtk_->onRender);
  vtk_->window->AddObserver(vtkCommand::EndEvent, vtk_->onRender);
}

SceneView::~SceneView() {
  progressive_.reset();
  mode_.reset();
  retired_.reset();
  // The actors go before the renderer they are in.
  box_.reset();
  paths_.reset();
  handles_.reset();
  lines_.reset();
  planes_.reset();
  cloud_.reset();
  vtk_->orientation->SetEnabled(0);
  vtk_->scale.reset();
}

void SceneView::setColorMode(ColorMode mode) {
  cloud_->setColorMode(mode);
  requestRender();
}

ColorMode SceneView::colorMode() const { return cloud_->colorMode(); }
bool SceneView::cloudHasColor() const { return cloud_->hasColor(); }

void SceneView::setPointSize(double pixels) {
  fixed_point_px_ = pixels;
  updatePointSize();
  requestRender();
}

void SceneView::updatePointSize() {
  const double px =
      fixed_point_px_ > 0 ? fixed_point_px_ : pointSizeFor(cloud_->spacing(), metresPerPixel(vtk_->renderer));
  if (px == point_px_) return;
  point_px_ = px;
  cloud_->setPointSize(px);
}

void SceneView::setLayerVisible(Layer layer, bool visible) {
  layers_[static_cast<int>(layer)] = visible;
  cloud_->setVisible(layers_[static_cast<int>(Layer::Cloud)]);
  planes_->setVisible(layers_[static_cast<int>(Layer::Planes)]);
  lines_->setVisible(layers_[static_cast<int>(Layer::Lines)], layers_[static_cast<int>(Layer::Corners)]);
  handles_->setVisible(layers_[static_cast<int>(Layer::Lines)]);
  paths_->setVisible(layers_[static_cast<int>(Layer::Lines)]);
  vtk_->scale->setVisible(layers_[static_cast<int>(Layer::Scale)]);
  rebuildFrames();
  requestRender();
}

Eigen::AlignedBox3d SceneView::sceneBounds() const {
  // With seams found, the views frame them and their surroundings: the table
  // around a part is not what the operator works on.
  Eigen::AlignedBox3d seams;
  for (const auto& l : session_->lines().lines()) {
    seams.extend(l.p0);
    seams.extend(l.p1);
  }
  if (seams.isEmpty()) return bounds_;
  const double margin = std::max(0.08, 0.35 * seams.diagonal().norm());
  seams.min() -= Eigen::Vector3d::Constant(margin);
  seams.max() += Eigen::Vector3d::Constant(margin);
  const Eigen::AlignedBox3d both = bounds_.isEmpty() ? seams : seams.intersection(bounds_);
  return both.isEmpty() ? seams : both;
}

double SceneView::tubeRadius() const {
  const double diagonal = bounds_.isEmpty() ? 1.0 : bounds_.diagonal().norm();
  // Thick enough to stand out of the sensor noise around a concave seam.
  return std::max(0.0025, 0.004 * diagonal);
}

void SceneView::setDrawBudget(std::size_t points) {
  const auto cloud = session_->cloud();
  cloud_->setDrawBudget(points, cloud.get());
  if (cloud) {
    const QString note = drawnPointsNote();
    emit statusMessage(note.isEmpty() ? tr("Drawing all %1 points.").arg(cloud_->pointCount()) : note);
  }
  requestRender();
}

std::size_t SceneView::drawBudget() const { return cloud_->drawBudget(); }

QString SceneView::drawnPointsNote() const {
  if (cloud_->pointCount() >= cloud_->finiteCount()) return {};
  return tr("Drawing an even %1 M of the cloud's %2 M points (View > Points drawn at most).")
      .arg(double(cloud_->pointCount()) / 1e6, 0, 'f', 1)
      .arg(double(cloud_->finiteCount()) / 1e6, 0, 'f', 1);
}

void SceneView::rebuildCloud() {
  bounds_.setEmpty();
  if (auto cloud = session_->cloud()) {
    cloud_->setCloud(cloud);
    bounds_ = robustBounds(*cloud);
    cloud_->setLod(false);
    had_lines_ = false;
    camera_moved_ = false;
    if (session_->camera().valid)
      setCameraState(session_->camera());
    else
      applyPreset(ViewPreset::Sensor);
  } else {
    cloud_->clear();
  }
  point_px_ = 0;  // set again, for the new actors
  updatePointSize();
  rebuildFrames();
  rebuildDetection();
}

void SceneView::rebuildDetection() {
  const auto result = session_->result();
  cloud_->setResult(result);
  planes_->setPlanes(session_->cloud().get(), result.get());
  std::vector<Eigen::Vector3d> corners;
  if (result)
    for (const auto& c : result->corners) corners.push_back(c.point);
  lines_->setCorners(corners, tubeRadius());
  rebuildLines();
  rebuildPaths();
  // The first seams of a cloud: frame them, unless the operator has placed the camera.
  const bool hasLines = !session_->lines().empty();
  if (hasLines && !had_lines_ && !camera_moved_ && session_->hasCloud()) applyPreset(ViewPreset::Sensor);
  had_lines_ = hasLines;
}

const edit::LineSet& SceneView::shownLines() const {
  return session_->preview() ? *session_->preview() : session_->lines();
}

void SceneView::rebuildLines() {
  lines_->setLines(shownLines(), session_->selection(), tubeRadius());
  handles_->setSelection(shownLines(), session_->selection(), tubeRadius());
  if (mode_) mode_->linesChanged();
  requestRender();
}

void SceneView::rebuildPaths() {
  paths_->setPaths(session_->paths(), tubeRadius(), 10, session_->pathSelection());
  requestRender();
}

int SceneView::pathGlyphCount() const { return paths_->glyphCount(); }

void SceneView::rebuildFrames() {
  // Small: the frames mark where the sensor and the robot are, they are not the subject.
  const double length = bounds_.isEmpty() ? 0.03 : std::clamp(0.02 * bounds_.diagonal().norm(), 0.015, 0.2);
  const bool axes = layers_[static_cast<int>(Layer::Axes)];
  if (auto cloud = session_->cloud()) {
    vtk_->sensorAxes->place(cloud->sensor_origin.cast<double>(), Eigen::Matrix3d::Identity(), length);
    vtk_->sensorAxes->setVisible(axes);
  } else {
    vtk_->sensorAxes->setVisible(false);
  }
  if (const auto& calibration = session_->calibration()) {
    // The robot's origin and axes seen from the sensor: the inverse transform.
    const SimilarityTransform inv = calibration->transform.inverse();
    vtk_->robotAxes->place(inv.apply(Eigen::Vector3d::Zero()), inv.rotation, length);
    vtk_->robotAxes->setVisible(axes);
  } else {
    vtk_->robotAxes->setVisible(false);
  }
  requestRender();
}

void SceneView::applyPreset(ViewPreset preset) {
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  const Eigen::Vector3d origin =
      session_->cloud() ? Eigen::Vector3d(session_->cloud()->sensor_origin.cast<double>()) : Eigen::Vector3d::Zero();
  const int* size = vtk_->window->GetSize();
  const double aspect = size[1] > 0 ? double(size[0]) / double(size[1]) : 1.0;
  const CameraPose pose =
      presetPose(preset, sceneBounds(), origin, cloud_->upDirection(), camera->GetViewAngle(), aspect);
  camera_moved_ = false;
  camera->SetPosition(pose.position.data());
  camera->SetFocalPoint(pose.focal_point.data());
  camera->SetViewUp(pose.view_up.data());
  resetClipping();
  requestRender();
}

bool SceneView::lookAlongSelection() {
  if (session_->selection().empty()) return false;
  const edit::EditableLine* l = session_->lines().find(session_->selection().front());
  if (!l) return false;
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  const CameraPose pose = lookAlongLine(l->p0, l->p1, cloud_->upDirection(), camera->GetViewAngle());
  camera->SetPosition(pose.position.data());
  camera->SetFocalPoint(pose.focal_point.data());
  camera->SetViewUp(pose.view_up.data());
  resetClipping();
  requestRender();
  return true;
}

CameraState SceneView::cameraState() const {
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  CameraState s;
  s.valid = true;
  camera->GetPosition(s.position.data());
  camera->GetFocalPoint(s.focal_point.data());
  camera->GetViewUp(s.view_up.data());
  s.view_angle = camera->GetViewAngle();
  return s;
}

void SceneView::setCameraState(const CameraState& s) {
  if (!s.valid) return;
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->SetPosition(s.position.data());
  camera->SetFocalPoint(s.focal_point.data());
  camera->SetViewUp(s.view_up.data());
  camera->SetViewAngle(s.view_angle);
  camera_moved_ = true;
  resetClipping();
  requestRender();
}

void SceneView::setInteracting(bool interacting) {
  interacting_ = interacting;
  if (interacting) camera_moved_ = true;
  if (cloud_->pointCount() <= kAlwaysWhole) return;
  if (interacting) {
    settle_render_.stop();
    progressive_->abandon();
    cloud_->setLod(true);
  } else {
    settle_render_.start();
  }
}

void SceneView::requestRender() {
  progressive_->abandon();
  if (!isVisible()) {
    progressive_->renderEnded();  // nothing to show: no screen held
    return;
  }
  lod_render_.start();
  if (cloud_->pointCount() > kAlwaysWhole) settle_render_.start();
}

void SceneView::renderNow(bool lod) {
  progressive_->abandon();
  lod_render_.stop();
  if (!lod) settle_render_.stop();
  cloud_->setLod(lod || interacting_);
  vtk_->window->Render();
}

void SceneView::renderFull() { renderNow(false); }

// The whole cloud, in pieces when it has several (the view takes input between them).
void SceneView::renderAtRest(double frame_ms) {
  lod_render_.stop();
  settle_render_.stop();
  cloud_->setLod(false);
  if (!progressive_->start(frame_ms > 0 ? frame_ms : kLodTargetMs)) vtk_->window->Render();
}

void SceneView::showSubsetThenSettle() {
  cloud_->setLod(cloud_->pointCount() > kAlwaysWhole);
  settle_render_.start();
}

bool SceneView::wholeCloudShown() const { return !cloud_->lod() && !progressive_->active(); }

int SceneView::lastRestRenders() const { return progressive_->lastRenders(); }

// Near and far planes around the whole cloud (not the pieces of it drawn now) and the scene.
void SceneView::resetClipping() {
  double scene[6];
  vtk_->renderer->ComputeVisiblePropBounds(scene);
  Eigen::AlignedBox3d box;
  if (scene[0] <= scene[1])
    box = Eigen::AlignedBox3d(Eigen::Vector3d(scene[0], scene[2], scene[4]),
                              Eigen::Vector3d(scene[1], scene[3], scene[5]));
  if (cloud_->pointCount() > 0) box.extend(cloud_->bounds());
  if (box.isEmpty()) return;
  double b[6] = {box.min().x(), box.max().x(), box.min().y(), box.max().y(), box.min().z(), box.max().z()};
  vtk_->renderer->ResetCameraClippingRange(b);
}

vtkRenderer* SceneView::renderer() const { return vtk_->renderer; }

QImage SceneView::grabView() {
  renderFull();
  return widget_->grabFramebuffer();
}

ScreenProjection SceneView::projection() const {
  ScreenProjection p;
  const int* size = vtk_->window->GetSize();
  p.width = std::max(1, size[0]);
  p.height = std::max(1, size[1]);
  vtkMatrix4x4* m = vtk_->renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      double(p.width) / double(p.height), -1, 1);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) p.world_to_ndc(r, c) = m->GetElement(r, c);
  return p;
}

QPoint SceneView::screenPosition(const Eigen::Vector3d& world) const {
  Eigen::Vector2d px;
  if (!projection().toScreen(world, px)) return QPoint(-1, -1);
  const double ratio = widget_->devicePixelRatioF();
  return QPoint(static_cast<int>(std::lround(px.x() / ratio)), static_cast<int>(std::lround(px.y() / ratio)));
}

void SceneView::setPassThroughBoxVisible(bool visible) {
  box_->setVisible(visible);
  if (!visible) setInsideMask(nullptr);
  requestRender();
}

void SceneView::setPassThroughBox(const Eigen::AlignedBox3d& box) {
  box_->setBox(box);
  requestRender();
}

Eigen::AlignedBox3d SceneView::passThroughBox() const { return box_->box(); }

void SceneView::setMarkMask(const std::vector<std::uint8_t>* marked, Rgb colour) {
  cloud_->setMarkMask(marked, colour);
  requestRender();
}

void SceneView::setInsideMask(const std::vector<std::uint8_t>* inside) {
  cloud_->setInsideMask(inside);
  requestRender();
}

int SceneView::lineAt(const QPoint& pixel) const {
  if (!layers_[static_cast<int>(Layer::Lines)]) return -1;
  const double ratio = widget_->devicePixelRatioF();
  std::vector<SegmentOnScreen> segments;
  for (const auto& l : shownLines().lines()) segments.push_back({l.uid, l.p0, l.p1});
  return pickSegment(projection(), segments, Eigen::Vector2d(pixel.x() * ratio, pixel.y() * ratio), 6.0 * ratio);
}

}  // namespace seamline::app
