#include "app/input_guards.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QScrollBar>
#include <QVariant>

namespace seamline::app {

namespace {

// A field that changes its value under the wheel: spin boxes, combo boxes and
// sliders, not the scroll bars the wheel is for.
bool takesWheelValues(const QWidget* w) {
  if (qobject_cast<const QScrollBar*>(w)) return false;
  return qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QComboBox*>(w) ||
         qobject_cast<const QAbstractSlider*>(w);
}

constexpr const char* kCommitted = "seamlineCommittedText";
constexpr const char* kWatched = "seamlineCommitWatched";

// The text of a field a person types into (a line edit or a spin box), or null.
const QWidget* textField(const QObject* o) {
  if (auto* s = qobject_cast<const QAbstractSpinBox*>(o)) return s;
  if (auto* e = qobject_cast<const QLineEdit*>(o)) return e;
  return nullptr;
}

QString textOf(const QWidget* w) {
  if (auto* s = qobject_cast<const QAbstractSpinBox*>(w)) return s->text();
  return static_cast<const QLineEdit*>(w)->text();
}

// A person typed into the field since its text was last set or committed: its
// line edit is modified (a spin box's text set by the program, after an undo say,
// is not) and the text is not the one committed by Enter.
bool typedSinceCommit(const QWidget* field, const QVariant& committed) {
  const auto* edit = qobject_cast<const QLineEdit*>(field);
  if (!edit) edit = field->findChild<const QLineEdit*>(QString(), Qt::FindDirectChildrenOnly);
  if (edit && !edit->isModified()) return false;
  return !committed.isValid() || committed.toString() != textOf(field);
}

}  // namespace

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
  if (!watched->isWidgetType()) return false;
  auto* w = static_cast<QWidget*>(watched);
  if (event->type() == QEvent::Polish && takesWheelValues(w) && (w->focusPolicy() & Qt::WheelFocus) == Qt::WheelFocus) {
    // Otherwise the wheel itself gives the focus, and the value changes.
    w->setFocusPolicy(Qt::StrongFocus);
    return false;
  }
  if (event->type() == QEvent::Wheel && takesWheelValues(w) && !w->hasFocus()) {
    // Not for this field: ignored, the event goes on to the scroll area around it.
    event->ignore();
    return true;
  }
  return false;
}

bool UndoGuard::eventFilter(QObject* watched, QEvent* event) {
  const QWidget* field = textField(watched);
  if (!field) return false;
  if (event->type() == QEvent::FocusIn) {
    watched->setProperty(kCommitted, textOf(field));
    // Enter (or leaving the field) commits: editingFinished comes while the key is
    // handled, after the field has taken the value and written it back.
    if (!watched->property(kWatched).toBool()) {
      watched->setProperty(kWatched, true);
      auto record = [watched, field] { watched->setProperty(kCommitted, textOf(field)); };
      if (auto* spin = qobject_cast<const QAbstractSpinBox*>(field))
        connect(spin, &QAbstractSpinBox::editingFinished, this, record);
      else
        connect(static_cast<const QLineEdit*>(field), &QLineEdit::editingFinished, this, record);
    }
    return false;
  }
  if (event->type() != QEvent::ShortcutOverride) return false;
  auto* key = static_cast<QKeyEvent*>(event);
  if (!key->matches(QKeySequence::Undo) && !key->matches(QKeySequence::Redo)) return false;
  if (typedSinceCommit(field, watched->property(kCommitted))) return false;  // the field's own undo
  // Not accepted, not delivered: the shortcut map gives it to the window's action.
  event->ignore();
  return true;
}

}  // namespace seamline::app
