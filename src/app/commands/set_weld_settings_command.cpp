#include "app/commands/set_weld_settings_command.h"

namespace seamline::app {

SetWeldSettingsCommand::SetWeldSettingsCommand(Session* session, WeldSettings after, const QString& text)
    : session_(session), before_(session->weld()), after_(std::move(after)) {
  setText(text);
}

void SetWeldSettingsCommand::undo() { session_->setWeldSettings(before_, UndoAccess()); }

void SetWeldSettingsCommand::redo() { session_->setWeldSettings(after_, UndoAccess()); }

}  // namespace seamline::app
