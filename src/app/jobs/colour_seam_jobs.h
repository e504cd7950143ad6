#pragma once
// The colour seam in the workbench: the live mask, the path extracted off the UI
// thread (re-run from the stage a change affects), the path's edits as undo
// steps, and its export.
#include <QObject>
#include <QString>

#include <cstdint>
#include <functional>
#include <vector>

#include "core/config.h"
#include "core/oriented_path.h"

namespace seamline::app {

class JobGate;
class Notices;
class Session;

class ColourSeamJobs : public QObject {
  Q_OBJECT
 public:
  ColourSeamJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent = nullptr);

  // The colour mask of `params` over the cloud (1 per point) and its count: for
  // the colour tool's live view (a pass over the cloud, on the UI thread).
  std::vector<std::uint8_t> previewMask(const SeamParams& params, std::size_t* marked) const;
  using PathTool = std::function<std::vector<OrientedPath>(const std::vector<OrientedPath>&)>;
  // Undoable: an edit of the colour-seam paths (delete, trim, reverse).
  bool applyPathEdit(const PathTool& tool, const QString& text);
  // The path file v1 of the colour-seam path, in the sensor or the robot frame.
  bool exportPath(const QString& path, bool robot_frame);

 public slots:
  // The colour seam of the cloud with `params` (off the UI thread); its path
  // replaces the previous one, as one undo step.
  void extract(const SeamParams& params);

 signals:
  void finished(bool ok);

 private:
  Session* session_;
  JobGate* gate_;
  Notices* notices_;
};

}  // namespace seamline::app
