#pragma once
#include <QUndoCommand>

#include "app/session.h"

namespace seamline::app {

// One edit in the Poses panel (a default, a seam's own value, Own settings on or
// off, a writer name): the settings before and after, so undo is exact.
class SetWeldSettingsCommand : public QUndoCommand {
 public:
  SetWeldSettingsCommand(Session* session, WeldSettings after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  Session* session_;
  WeldSettings before_, after_;
};

}  // namespace seamline::app
