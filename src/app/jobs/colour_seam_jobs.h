#pragma once
// The colour seam in the workbench: the live mask, and the paths extracted off
// the UI thread (re-run from the stage a change affects), one per marker blob
// or the chosen blob's; their edits and export are PathEdits'.
#include <QObject>
#include <QString>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/oriented_path.h"
#include "core/types.h"

namespace seamline::seam {
struct SeamResult;
}

namespace seamline::app {

struct JobOutcome;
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

 public slots:
  // The colour seam of the cloud with `params` (off the UI thread): the path of
  // `params.blob`'s blob and, with `every_blob`, one of every other blob's too;
  // they replace the previous colour paths (the curves stay), as one undo step.
  void extract(const SeamParams& params, bool every_blob = false);

 signals:
  void finished(bool ok);

 private:
  void landExtraction(const JobOutcome& outcome, const std::shared_ptr<const PointCloud>& cloud,
                      const std::shared_ptr<const seam::SeamResult>& next, const SeamParams& params,
                      const std::vector<std::vector<OrientedPoint>>& others, const std::vector<std::string>& skipped);
  Session* session_;
  JobGate* gate_;
  Notices* notices_;
};

}  // namespace seamline::app
