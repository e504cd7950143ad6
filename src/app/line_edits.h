#pragma once
// What the operator does to the lines: every tool's edit (typed in the
// inspector, dragged in the view) and the Keep boxes, each one undo step, and
// the lines file of the chosen lines.
#include <QObject>
#include <QString>

#include <functional>
#include <vector>

#include "edit/line_edit.h"
#include "edit/line_set.h"

namespace seamline::app {

class Notices;
class Session;

struct ExportRequest {
  QString path;
  edit::LineChoice choice = edit::LineChoice::Kept;
  bool robot_frame = false;  // needs a calibration
};

class LineEdits : public QObject {
  Q_OBJECT
 public:
  LineEdits(Session* session, Notices* notices, QObject* parent = nullptr);

  using Tool = std::function<edit::LineEdit(const edit::LineSet&)>;
  // Undoable: an edit built from the current lines (a tool of edit/line_ops.h).
  // False, with the reason in the status and the log, when the tool does not apply.
  bool apply(const Tool& tool);
  // Undoable: the kept flag of lines.
  void setKept(const std::vector<int>& uids, bool kept);
  // The lines file v1 of the chosen lines (atomically); false with the reason shown.
  bool exportLines(const ExportRequest& request);

 private:
  Session* session_;
  Notices* notices_;
};

}  // namespace seamline::app
