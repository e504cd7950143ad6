#include "app/commands/replace_detection_command.h"

#include "app/commands/set_weld_settings_command.h"

namespace seamline::app {

ReplaceDetectionCommand::ReplaceDetectionCommand(Session* session, Detection after, const QString& text)
    : QUndoCommand(text), session_(session), before_(session->detection()), after_(std::move(after)) {}

void pushDetection(Session* session, Detection after, const WeldSettings& weld, const QString& text) {
  QUndoStack* undo = session->undoStack();
  const bool welds = weld != session->weld();
  if (welds) undo->beginMacro(text);
  undo->push(new ReplaceDetectionCommand(session, std::move(after), text));
  if (welds) {
    undo->push(new SetWeldSettingsCommand(session, weld, text));
    undo->endMacro();
  }
}

void ReplaceDetectionCommand::undo() { session_->setDetection(before_, UndoAccess()); }
void ReplaceDetectionCommand::redo() { session_->setDetection(after_, UndoAccess()); }

}  // namespace seamline::app
