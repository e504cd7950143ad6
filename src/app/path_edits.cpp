#include "app/path_edits.h"

#include <algorithm>

#include "app/commands/path_edit_command.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/seam_paths.h"
#include "app/session.h"
#include "core/errors.h"
#include "seam/path_file.h"
#include "seam/paths_file.h"

namespace seamline::app {

namespace {
bool contains(const std::vector<int>& ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }
}  // namespace

PathEdits::PathEdits(Session* session, Notices* notices, QObject* parent)
    : QObject(parent), session_(session), notices_(notices) {}

bool PathEdits::fail(const QString& message) {
  notices_->warning(message);
  emit notices_->status(message);
  return false;
}

bool PathEdits::apply(const std::vector<int>& ids, const Tool& tool, const QString& text) {
  std::vector<OrientedPath> after = session_->paths();
  int changed = 0;
  try {
    for (auto& p : after)
      if (contains(ids, p.id)) {
        p = tool(p);
        ++changed;
      }
  } catch (const Error& err) {
    return fail(qs(err.what()));
  }
  if (changed == 0) return fail(tr("%1: select a path first (a path row in the lines table)").arg(text));
  if (after == session_->paths()) return true;  // nothing to undo
  session_->undoStack()->push(new PathEditCommand(session_, std::move(after), text));
  return true;
}

bool PathEdits::setKept(const std::vector<int>& ids, bool kept) {
  return apply(
      ids,
      [kept](const OrientedPath& p) {
        OrientedPath q = p;
        q.kept = kept;
        return q;
      },
      ids.size() == 1 ? (kept ? tr("Keep the path") : tr("Drop the path"))
                      : (kept ? tr("Keep %1 paths") : tr("Drop %1 paths")).arg(ids.size()));
}

bool PathEdits::trim(const std::vector<int>& ids, edit::PathEnd end, double metres) {
  return apply(
      ids, [end, metres](const OrientedPath& p) { return edit::trimPath(p, end, metres); },
      (end == edit::PathEnd::Start ? tr("Trim the path's start by %1 mm") : tr("Trim the path's end by %1 mm"))
          .arg(metres * 1000, 0, 'f', 1));
}

bool PathEdits::reverse(const std::vector<int>& ids) {
  return apply(
      ids, [](const OrientedPath& p) { return edit::reversePath(p); },
      ids.size() == 1 ? tr("Reverse the path") : tr("Reverse %1 paths").arg(ids.size()));
}

bool PathEdits::remove(const std::vector<int>& ids) {
  std::vector<OrientedPath> after;
  for (const auto& p : session_->paths())
    if (!contains(ids, p.id)) after.push_back(p);
  if (after.size() == session_->paths().size()) return fail(tr("Delete: select a path first"));
  const std::size_t gone = session_->paths().size() - after.size();
  session_->undoStack()->push(new PathEditCommand(session_, std::move(after),
                                                  gone == 1 ? tr("Delete the path") : tr("Delete %1 paths").arg(gone)));
  return true;
}

bool PathEdits::exportPaths(const QString& path, bool robot_frame) {
  if (std::none_of(session_->paths().begin(), session_->paths().end(), [](const OrientedPath& p) { return p.kept; })) {
    emit notices_->error(tr("Nothing to export"),
                         session_->paths().empty()
                             ? tr("There is no path: extract a colour seam, or detect the seams of a pipe on a plate.")
                             : tr("No path is kept: check Keep for a path row in the lines table."));
    return false;
  }
  if (robot_frame && !session_->calibration() && !session_->cloudInRobotFrame()) {
    emit notices_->error(tr("No calibration"),
                         tr("The robot frame needs a calibration: load one first (File > Load calibration)."));
    return false;
  }
  const std::optional<SimilarityTransform> transform = session_->exportTransform(robot_frame);
  const SimilarityTransform* robot = transform ? &*transform : nullptr;
  const std::vector<OrientedPath> kept = keptPathsForExport(session_->paths(), nullptr);
  const bool asPathFile = kept.size() == 1 && !isCurve(kept.front());
  try {
    if (asPathFile) {
      seam::writePathFile(kept.front().points, robot, path.toStdString());
    } else {
      seam::PathsFile file;
      file.frame = robot ? "robot" : "sensor";
      file.seams = keptPathsForExport(session_->paths(), robot);
      seam::writePathsFile(file, path.toStdString());
    }
  } catch (const Error& e) {
    emit notices_->error(tr("Export failed"), qs(e.what()));
    return false;
  }
  std::size_t samples = 0;
  for (const auto& p : kept) samples += p.points.size();
  notices_->done(tr("Exported %1 path(s) (%2 samples) to %3 as a %4 file (frame: %5)")
                     .arg(kept.size())
                     .arg(samples)
                     .arg(path, asPathFile ? "path" : "paths", robot ? "robot" : "sensor"));
  return true;
}

}  // namespace seamline::app
