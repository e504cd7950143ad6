#pragma once
// What the operator does to the path seams (the colour paths and the curved
// edge seams): keep or drop, trim either end, reverse, delete, each one undo
// step over the chosen paths, and the export of the kept ones.
#include <QObject>
#include <QString>

#include <functional>
#include <vector>

#include "core/oriented_path.h"
#include "edit/path_ops.h"

namespace seamline::app {

class Notices;
class Session;

class PathEdits : public QObject {
  Q_OBJECT
 public:
  PathEdits(Session* session, Notices* notices, QObject* parent = nullptr);

  // A change of one path (a tool of edit/path_ops.h).
  using Tool = std::function<OrientedPath(const OrientedPath&)>;
  // Undoable: `tool` on each path of `ids` (the others stay). False, with the
  // reason in the status and the log, when no id names a path or the tool
  // refuses one (then nothing changes).
  bool apply(const std::vector<int>& ids, const Tool& tool, const QString& text);
  bool setKept(const std::vector<int>& ids, bool kept);
  bool trim(const std::vector<int>& ids, edit::PathEnd end, double metres);
  bool reverse(const std::vector<int>& ids);
  bool remove(const std::vector<int>& ids);

  // The kept paths, atomically: one colour path is a path file v1 (what
  // extract-seam writes); several, or curves, a paths file v1 (what
  // detect-edges --curves writes), numbered 0, 1, ... in the document's order (the unsorted table's).
  // False with the reason shown.
  bool exportPaths(const QString& path, bool robot_frame);

 private:
  bool fail(const QString& message);
  Session* session_;
  Notices* notices_;
};

}  // namespace seamline::app
