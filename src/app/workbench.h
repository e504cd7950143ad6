#pragma once
// The workbench's document and what runs on it: the session (the single source
// of truth), the one job gate every engine call goes through, the notices the
// operator reads, and one object per job: the document's files, the detection,
// the colour seam, the calibration, the hand-eye calibration, the line and path edits. The window's tools call
// these; the tests drive the same objects through the real actions.
#include <QObject>

#include <memory>

#include "app/jobs/calibration_jobs.h"
#include "app/jobs/colour_seam_jobs.h"
#include "app/jobs/detection_jobs.h"
#include "app/jobs/document_jobs.h"
#include "app/jobs/hand_eye_jobs.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/line_edits.h"
#include "app/path_edits.h"
#include "app/session.h"

namespace seamline::app {

class Workbench : public QObject {
  Q_OBJECT
 public:
  explicit Workbench(QObject* parent = nullptr);
  ~Workbench() override;

  Session* session() { return &session_; }
  JobGate* jobs() { return &gate_; }
  Notices* notices() { return &notices_; }
  DocumentJobs* documents() { return &documents_; }
  DetectionJobs* detection() { return &detection_; }
  ColourSeamJobs* colourSeam() { return &colour_seam_; }
  CalibrationJobs* calibration() { return &calibration_; }
  HandEyeJobs* handEye() { return &hand_eye_; }
  LineEdits* edits() { return &edits_; }
  PathEdits* pathEdits() { return &path_edits_; }

  // Idle: no job runs and no parameter change waits for its re-run.
  bool idle() const { return !gate_.busy() && !detection_.hasPendingConfig(); }

 public slots:
  // The running job, whatever it is, and a re-run that waits.
  void cancel();

 private:
  // Declared in the order they are built: each part gets the ones before it.
  Session session_;
  JobGate gate_;
  Notices notices_;
  DetectionJobs detection_;
  DocumentJobs documents_;
  ColourSeamJobs colour_seam_;
  CalibrationJobs calibration_;
  HandEyeJobs hand_eye_;
  LineEdits edits_;
  PathEdits path_edits_;
};

}  // namespace seamline::app
