#pragma once
// What the mouse and the keys do in the 3D view, as one object per mode: select
// (a click selects a line or shows a point; a press on a selected line's handle
// or ring starts a drag; Ctrl+Shift starts a box), drag a handle, box the lines
// in a rectangle, add a line by two clicks, pick a point for a tool. One mode is
// active at a time; Esc cancels it and the view falls back to select.
#include <QPoint>
#include <QString>

#include <Eigen/Core>

#include <cstdint>
#include <memory>

#include "app/view/interaction_style.h"
#include "app/view/picking.h"

class QRubberBand;
class QWidget;

namespace seamline::edit {
class LineEdit;
class LineSet;
}  // namespace seamline::edit

namespace seamline::app {

class CloudActor;
class EditHandles;
class Session;
enum class PickPurpose;

// What a mode may use of the view (the view implements it).
class ModeHost {
 public:
  virtual ~ModeHost() = default;
  virtual Session* session() const = 0;
  virtual ScreenProjection projection() const = 0;
  virtual double pixelRatio() const = 0;              // device pixels per widget pixel
  virtual int lineAt(const QPoint& pixel) const = 0;  // widget pixels
  virtual const edit::LineSet& shownLines() const = 0;
  virtual EditHandles* handles() = 0;
  virtual CloudActor* cloudActor() = 0;
  virtual QRubberBand* band() = 0;
  virtual QWidget* surface() = 0;  // the widget the mouse is on (its cursor)
  virtual double tubeRadius() const = 0;
  virtual Eigen::Vector3d viewDirection() const = 0;
  virtual void setInteracting(bool interacting) = 0;
  virtual void requestRender() = 0;
  virtual void renderNow() = 0;  // a drag's frame: at once, the subset
  // The cloud point under a widget pixel (within 4 pixels), or -1.
  virtual std::int64_t pointAt(const QPoint& pixel) const = 0;
  // The view's signals, raised for the mode.
  virtual void status(const QString& text) = 0;
  virtual void pointPicked(const Eigen::Vector3d& point, int plane) = 0;
  virtual void editFinished(const edit::LineEdit& edit) = 0;
  virtual void lineDrawn(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) = 0;
  virtual void toolPointPicked(PickPurpose purpose, std::int64_t index, const Eigen::Vector3d& point,
                               const QPoint& pixel) = 0;
  // Another mode takes over now (this one is deleted after the current call).
  virtual void switchTo(std::unique_ptr<class InteractionMode> next) = 0;
  // The mode is done: the view goes back to select.
  virtual void finishMode() = 0;
  // A click as the select mode takes it (a drag that hardly moved).
  virtual void click(const QPoint& pixel, bool ctrl) = 0;
};

class InteractionMode {
 public:
  explicit InteractionMode(ModeHost* host) : host_(host) {}
  virtual ~InteractionMode() = default;
  // A left press (device pixels in `m`): true when the mode takes the drag that follows.
  virtual bool press(const MouseState&) { return false; }
  virtual void move(const MouseState&) {}
  virtual void release(const MouseState&) {}
  // A left click (press and release on one spot), in widget pixels.
  virtual void click(const QPoint&, bool /*ctrl*/) {}
  // The mouse moved with no button down.
  virtual void hover(const MouseState&) {}
  // Esc, or another mode taking over: undo what the mode showed, say so.
  virtual void cancel() {}
  // The lines shown changed (a line under the mouse may be gone).
  virtual void linesChanged() {}

 protected:
  ModeHost* host_;
};

}  // namespace seamline::app
