#pragma once
// Dragging a selected line by hand: an end handle, the ring (a turn about the
// view axis) or the line itself, free in the view plane, along the line (Shift)
// or on its plane facing the camera (Ctrl). The view draws the subset of the
// cloud and the dragged lines as a preview; the release is one edit (one undo
// step); a release that hardly moved is a click.
#include <optional>

#include "app/view/line_drag.h"
#include "app/view/modes/interaction_mode.h"

namespace seamline::app {

// What a press at `m` grabs of the selected lines: an end handle first, then the
// ring, then a selected line itself; nothing when the press misses them.
std::optional<LineDrag> grabAt(ModeHost* host, const MouseState& m);

class DragMode : public InteractionMode {
 public:
  DragMode(ModeHost* host, const LineDrag& drag, const MouseState& press);
  void move(const MouseState& m) override;
  void release(const MouseState& m) override;
  void cancel() override;

 private:
  LineDrag drag_;
  DragConstraint constraint_;
  QPoint press_;  // device pixels
};

}  // namespace seamline::app
