#include "app/workbench.h"

namespace seamline::app {

Workbench::Workbench(QObject* parent)
    : QObject(parent),
      detection_(&session_, &gate_, &notices_),
      documents_(&session_, &gate_, &notices_, &detection_),
      colour_seam_(&session_, &gate_, &notices_),
      calibration_(&session_, &gate_, &notices_),
      hand_eye_(&session_, &gate_, &notices_),
      edits_(&session_, &notices_),
      path_edits_(&session_, &notices_) {}

// The gate (destroyed after the parts) cancels and joins a running job first:
// its completion, which would touch the parts, is dropped.
Workbench::~Workbench() { gate_.cancel(); }

void Workbench::cancel() {
  detection_.cancel();
  gate_.cancel();
}

}  // namespace seamline::app
