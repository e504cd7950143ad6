#include "app/commands/path_edit_command.h"

namespace seamline::app {

PathEditCommand::PathEditCommand(Session* session, std::vector<OrientedPath> after, const QString& text)
    : QUndoCommand(text),
      session_(session),
      before_(session->paths()),
      after_(std::move(after)),
      selection_before_(session->pathSelection()) {}

}  // namespace seamline::app
