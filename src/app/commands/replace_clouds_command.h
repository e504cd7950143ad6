#pragma once
// The session's clouds replaced within the document, as one undo step: a
// capture from another robot pose added to the ones before it, or the captures
// merged. Undo puts the clouds back with the detection and seam settings they had.
#include <QUndoCommand>

#include "app/session.h"

namespace seamline::app {

class ReplaceCloudsCommand : public QUndoCommand {
 public:
  // `after`'s detection keeps the session's parameters and has no result yet.
  ReplaceCloudsCommand(Session* session, std::vector<CloudSource> sources, std::shared_ptr<const PointCloud> cloud,
                       const QString& text);
  void undo() override { session_->restoreClouds(before_, UndoAccess()); }
  void redo() override { session_->restoreClouds(after_, UndoAccess()); }

 private:
  Session* session_;
  CloudState before_, after_;
};

}  // namespace seamline::app
