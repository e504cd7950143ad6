#pragma once
// Box selection: a rectangle dragged in the view (Ctrl+Shift+drag); the lines
// with both ends inside it become the selection.
#include <QPoint>

#include "app/view/modes/interaction_mode.h"

namespace seamline::app {

class BoxMode : public InteractionMode {
 public:
  BoxMode(ModeHost* host, const MouseState& press);
  void move(const MouseState& m) override;
  void release(const MouseState& m) override;
  void cancel() override;

 private:
  QPoint origin_;  // widget pixels
};

}  // namespace seamline::app
