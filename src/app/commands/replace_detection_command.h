#pragma once
// One detection run (or a parameter change and its re-run) as one undo step:
// the config, the result and the lines before and after.
#include <QUndoCommand>

#include "app/session.h"

namespace seamline::app {

class ReplaceDetectionCommand : public QUndoCommand {
 public:
  ReplaceDetectionCommand(Session* session, Detection after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  Session* session_;
  Detection before_, after_;
};

// `after` as one undo step named `text`; when `weld` differs from the session's
// (the own settings of paths that `after` replaces dropped), the weld settings
// change in the same step.
void pushDetection(Session* session, Detection after, const WeldSettings& weld, const QString& text);

}  // namespace seamline::app
