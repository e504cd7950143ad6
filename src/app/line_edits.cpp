#include "app/line_edits.h"

#include "app/commands/line_edit_command.h"
#include "app/commands/set_kept_command.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/session.h"
#include "core/errors.h"
#include "core/lines_file.h"

namespace seamline::app {

LineEdits::LineEdits(Session* session, Notices* notices, QObject* parent)
    : QObject(parent), session_(session), notices_(notices) {}

bool LineEdits::apply(const Tool& tool) {
  edit::LineEdit e;
  try {
    e = tool(session_->lines());
  } catch (const Error& err) {
    notices_->warning(qs(err.what()));
    emit notices_->status(qs(err.what()));
    return false;
  }
  if (e.empty()) return false;
  session_->undoStack()->push(new LineEditCommand(session_, std::move(e)));
  return true;
}

void LineEdits::setKept(const std::vector<int>& uids, bool kept) {
  std::vector<int> changing;
  for (int uid : uids) {
    const edit::EditableLine* l = session_->lines().find(uid);
    if (l && l->kept != kept) changing.push_back(uid);
  }
  if (!changing.empty()) session_->undoStack()->push(new SetKeptCommand(session_, changing, kept));
}

bool LineEdits::exportLines(const ExportRequest& request) {
  if (session_->lines().empty()) {
    emit notices_->error(tr("Nothing to export"), tr("There are no lines: detect seams first (Ctrl+D)."));
    return false;
  }
  if (request.robot_frame && !session_->calibration() && !session_->cloudInRobotFrame()) {
    emit notices_->error(tr("No calibration"),
                         tr("The robot frame needs a calibration: load one first (File > Load calibration)."));
    return false;
  }
  const std::optional<SimilarityTransform> transform = session_->exportTransform(request.robot_frame);
  const SimilarityTransform* robot = transform ? &*transform : nullptr;
  const LinesFile file = edit::toLinesFile(session_->lines(), request.choice, session_->selection(), robot);
  if (file.lines.empty()) {
    emit notices_->error(tr("Nothing to export"),
                         tr("No line matches the choice (for example no line is kept or selected)."));
    return false;
  }
  try {
    writeLinesFile(file, request.path.toStdString());
  } catch (const Error& e) {
    emit notices_->error(tr("Export failed"), qs(e.what()));
    return false;
  }
  notices_->done(tr("Exported %1 line(s) to %2 (frame: %3)").arg(file.lines.size()).arg(request.path, qs(file.frame)));
  return true;
}

}  // namespace seamline::app
