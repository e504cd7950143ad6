#pragma once
// Two application-wide event filters that keep a panel's fields from taking what
// belongs to the workbench:
// - WheelGuard: a spin box, slider or combo box takes the mouse wheel only when it
//   has the focus; otherwise the wheel scrolls the panel under it. Scrolling the
//   inspector moved a line end 1 mm per notch (13 undo steps for one scroll), and
//   over the parameters it changed a value and re-detected.
// - UndoGuard: Ctrl+Z / Ctrl+Shift+Z in a text field whose edit is committed (its
//   text is what it was when it got the focus or when Enter was last pressed) go to
//   the application's Undo / Redo, not to the field's own text history: right after
//   a typed edit the focus is still in the field, and its Undo is what was meant.
#include <QObject>

namespace seamline::app {

class WheelGuard : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override;
};

class UndoGuard : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override;
};

}  // namespace seamline::app
