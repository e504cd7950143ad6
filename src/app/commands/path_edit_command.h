#pragma once
// An edit of the path seams (keep, delete, trim an end, reverse) as one undo
// step: the paths before and after (a few hundred samples each: kept whole).
#include <QUndoCommand>

#include <vector>

#include "app/session.h"

namespace seamline::app {

class PathEditCommand : public QUndoCommand {
 public:
  PathEditCommand(Session* session, std::vector<OrientedPath> after, const QString& text);
  // Undo gives back the path selection too (a deleted path returns selected).
  void undo() override {
    session_->setPaths(before_, UndoAccess());
    session_->setPathSelection(selection_before_);
  }
  void redo() override { session_->setPaths(after_, UndoAccess()); }

 private:
  Session* session_;
  std::vector<OrientedPath> before_, after_;
  std::vector<int> selection_before_;
};

}  // namespace seamline::app
