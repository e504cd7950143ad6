#include "app/view/scene_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QKeyEvent>

#include "app/view/modes/point_modes.h"
#include "app/view/modes/select_mode.h"

// The view's interaction modes: which one is active, and the mouse and keys
// handed to it (the rest of the view is scene_view.cpp).

namespace seamline::app {

void SceneView::setMode(std::unique_ptr<InteractionMode> next, bool cancel_current) {
  if (cancel_current && mode_) mode_->cancel();
  // The mode that asked for this may still be running: it goes at the next event.
  retired_ = std::move(mode_);
  mode_ = std::move(next);
}

void SceneView::startAddLine() { setMode(std::make_unique<AddLineMode>(mode_host_), true); }

void SceneView::startPick(PickPurpose purpose, const QString& prompt) {
  setMode(std::make_unique<PickMode>(mode_host_, purpose, prompt), true);
}

PickPurpose SceneView::pickPurpose() const {
  const auto* pick = dynamic_cast<const PickMode*>(mode_.get());
  return pick ? pick->purpose() : PickPurpose::None;
}

bool SceneView::addingLine() const { return dynamic_cast<const AddLineMode*>(mode_.get()) != nullptr; }

void SceneView::cancelMode() {
  if (dynamic_cast<SelectMode*>(mode_.get())) return;
  mode_->cancel();
  setMode(std::make_unique<SelectMode>(mode_host_), false);
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  // A new size loses the render window's buffer: a cloud being drawn in pieces starts again.
  if (watched == widget_ && event->type() == QEvent::Resize) requestRender();
  if (watched == widget_ && event->type() == QEvent::KeyPress &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape && (addingLine() || pickPurpose() != PickPurpose::None)) {
    cancelMode();
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void SceneView::clickAt(const QPoint& pixel, bool ctrl) {
  retired_.reset();
  mode_->click(pixel, ctrl);
}

bool SceneView::press(const MouseState& m) {
  retired_.reset();
  return mode_->press(m);
}

void SceneView::drag(const MouseState& m) { mode_->move(m); }

void SceneView::release(const MouseState& m) { mode_->release(m); }

void SceneView::hover(const MouseState& m) {
  retired_.reset();
  mode_->hover(m);
}

}  // namespace seamline::app
