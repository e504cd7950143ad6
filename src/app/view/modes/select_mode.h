#pragma once
// The view's default mode: a click selects the line under it (Ctrl+click adds or
// removes it) or shows the point's coordinates and plane; a press on a selected
// line's end handle, ring or body starts a drag (drag_mode.h); Ctrl+Shift (or
// Alt, where the desktop leaves it) starts a box (box_mode.h); the line under
// the mouse is highlighted.
#include "app/view/modes/interaction_mode.h"

namespace seamline::app {

class SelectMode : public InteractionMode {
 public:
  using InteractionMode::InteractionMode;
  bool press(const MouseState& m) override;
  void click(const QPoint& pixel, bool ctrl) override;
  void hover(const MouseState& m) override;
  void cancel() override;
  void linesChanged() override;

 private:
  void showPoint(const QPoint& pixel);
  int hover_uid_ = -1;
};

}  // namespace seamline::app
