#include "app/commands/line_edit_command.h"

namespace seamline::app {

LineEditCommand::LineEditCommand(Session* session, edit::LineEdit edit)
    : QUndoCommand(QString::fromStdString(edit.text())),
      session_(session),
      edit_(std::move(edit)),
      selection_before_(session->selection()) {}

void LineEditCommand::redo() { session_->applyLineEdit(edit_, UndoAccess()); }

void LineEditCommand::undo() {
  session_->revertLineEdit(edit_, UndoAccess());
  session_->setSelection(selection_before_);
}

}  // namespace seamline::app
