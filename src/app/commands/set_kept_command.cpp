#include "app/commands/set_kept_command.h"

namespace seamline::app {

SetKeptCommand::SetKeptCommand(Session* session, std::vector<int> uids, bool kept)
    : session_(session), uids_(std::move(uids)), kept_(kept) {
  for (int uid : uids_) {
    const edit::EditableLine* l = session_->lines().find(uid);
    before_.push_back(l ? l->kept : kept);
  }
  setText(uids_.size() == 1 ? (kept ? QObject::tr("Keep line %1") : QObject::tr("Drop line %1"))
                                  .arg(QString::fromStdString(edit::lineLabel(uids_[0])))
                            : (kept ? QObject::tr("Keep %1 lines") : QObject::tr("Drop %1 lines")).arg(uids_.size()));
}

void SetKeptCommand::undo() {
  for (std::size_t i = 0; i < uids_.size(); ++i) session_->setLineKept(uids_[i], before_[i], UndoAccess());
}

void SetKeptCommand::redo() {
  for (int uid : uids_) session_->setLineKept(uid, kept_, UndoAccess());
}

}  // namespace seamline::app
