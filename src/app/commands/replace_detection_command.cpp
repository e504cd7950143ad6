#include "app/commands/replace_detection_command.h"

namespace seamline::app {

ReplaceDetectionCommand::ReplaceDetectionCommand(Session* session, Detection after, const QString& text)
    : QUndoCommand(text), session_(session), before_(session->detection()), after_(std::move(after)) {}

void ReplaceDetectionCommand::undo() { session_->setDetection(before_, UndoAccess()); }
void ReplaceDetectionCommand::redo() { session_->setDetection(after_, UndoAccess()); }

}  // namespace seamline::app
