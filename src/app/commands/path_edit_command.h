#pragma once
// An edit of the colour-seam paths (delete, trim an end, reverse) as one undo
// step: the paths before and after (a few hundred samples: kept whole).
#include <QUndoCommand>

#include <vector>

#include "app/session.h"

namespace seamline::app {

class PathEditCommand : public QUndoCommand {
 public:
  PathEditCommand(Session* session, std::vector<OrientedPath> after, const QString& text);
  void undo() override { session_->setPaths(before_, UndoAccess()); }
  void redo() override { session_->setPaths(after_, UndoAccess()); }

 private:
  Session* session_;
  std::vector<OrientedPath> before_, after_;
};

}  // namespace seamline::app
