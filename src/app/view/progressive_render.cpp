#include "app/view/progressive_render.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <QWidget>

#include <algorithm>
#include <cmath>

#include "app/view/cloud_actor.h"

namespace seamline::app {

ProgressiveRender::ProgressiveRender(QWidget* surface, vtkRenderWindow* window, vtkRenderer* cloud_renderer,
                                     CloudActor* cloud)
    : surface_(surface), window_(window), cloud_renderer_(cloud_renderer), cloud_(cloud) {
  next_.setSingleShot(true);
  next_.setInterval(0);  // input first: a timer of 0 ms runs after the events waiting
  QObject::connect(&next_, &QTimer::timeout, [this] { drawNext(); });
  restore_depth_ = vtkSmartPointer<vtkCallbackCommand>::New();
  restore_depth_->SetClientData(this);
  restore_depth_->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<ProgressiveRender*>(self)->putDepthBack(); });
  cloud_renderer_->AddObserver(vtkCommand::StartEvent, restore_depth_);
}

ProgressiveRender::~ProgressiveRender() {
  restore();
  cloud_renderer_->RemoveObserver(restore_depth_);
}

bool ProgressiveRender::start(double frame_ms) {
  abandon();
  const int* size = window_->GetSize();
  if (cloud_->pieceCount() < 2 || !cloud_->visible() || size[0] <= 0 || size[1] <= 0) return false;
  frame_ms_ = frame_ms;
  active_ = true;
  drawn_ = 0;
  pieces_ = cloud_->pieceCount();
  renders_ = 0;
  longest_ms_ = 0;
  total_.start();
  holdScreen(true);
  held_back_.clear();
  vtkRendererCollection* renderers = window_->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem())
    if (r != cloud_renderer_ && r->GetDraw()) {
      r->DrawOff();
      held_back_.emplace_back(r);
    }
  drawNext();
  return true;
}

void ProgressiveRender::drawNext() {
  if (!active_) return;
  if (cloud_->pieceCount() != pieces_) return giveUp();  // the cloud changed under the drawing
  std::size_t count = 1;
  if (ms_per_piece_ > 0) count = static_cast<std::size_t>(std::max(1.0, std::floor(frame_ms_ / ms_per_piece_)));
  count = std::min(count, pieces_ - drawn_);
  const bool last = drawn_ + count == pieces_;
  cloud_renderer_->SetErase(drawn_ == 0);
  cloud_->setPieceRange(drawn_, drawn_ + count);
  if (last)
    for (const auto& r : held_back_) r->DrawOn();
  QElapsedTimer clock;
  clock.start();
  own_render_ = true;
  window_->Render();
  own_render_ = false;
  if (!active_) return;  // given up inside the render (the window's size changed)
  ++renders_;
  drawn_ += count;
  if (!last) keepDepth();
  const double ms = static_cast<double>(clock.nsecsElapsed()) / 1e6;
  longest_ms_ = std::max(longest_ms_, ms);
  // The last render also draws the other renderers: it measures more than pieces.
  if (!last) ms_per_piece_ = ms_per_piece_ > 0 ? 0.5 * (ms_per_piece_ + ms / count) : ms / count;
  if (!last) {
    next_.start();
    return;
  }
  restore();
  last_renders_ = renders_;
  holdScreen(false);
  if (finished) finished(static_cast<double>(total_.nsecsElapsed()) / 1e6, longest_ms_);
}

void ProgressiveRender::giveUp() {
  abandon();
  if (gaveUp) gaveUp();
}

void ProgressiveRender::abandon() {
  if (!active_) return;
  next_.stop();
  restore();
}

void ProgressiveRender::renderEnded() {
  if (!active_ && screen_held_) holdScreen(false);
}

void ProgressiveRender::restore() {
  if (!active_) return;
  active_ = false;
  cloud_renderer_->EraseOn();
  cloud_->setPieceRange(0, static_cast<std::size_t>(-1));
  for (const auto& r : held_back_) r->DrawOn();
  held_back_.clear();
}

void ProgressiveRender::keepDepth() {
  const int* size = window_->GetSize();
  depth_.resize(static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]));
  window_->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, depth_.data());
}

// As the cloud's renderer starts a piece after the first. A window of another
// size has lost the pieces drawn: this render then draws everything instead.
void ProgressiveRender::putDepthBack() {
  if (!active_ || !own_render_ || drawn_ == 0) return;
  const int* size = window_->GetSize();
  if (size[0] <= 0 || size[1] <= 0 ||
      depth_.size() != static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1])) {
    abandon();
    return;
  }
  window_->SetZbufferData(0, 0, size[0] - 1, size[1] - 1, depth_.data());
}

// While the pieces accumulate, Qt must not show the render window's buffer:
// the widget's own buffer keeps the last whole picture.
void ProgressiveRender::holdScreen(bool hold) {
  if (hold == screen_held_) return;
  screen_held_ = hold;
  surface_->setUpdatesEnabled(!hold);
  if (!hold) surface_->update();
}

}  // namespace seamline::app
