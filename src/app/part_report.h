#pragma once
// File > Export report: the part's record for the integrator (issue 24, item 8)
// as HTML or PDF (through Qt's PDF writer, no printer needed): the kept seams
// with type, joint, length, fit-up and torch clearance, the calibration used
// with its residuals, the torch settings, and a picture of the 3D view.
#include <QImage>
#include <QString>

namespace seamline::app {

class Session;
struct TorchCheck;

struct ReportInput {
  const Session* session = nullptr;
  const TorchCheck* torch = nullptr;  // the last clearance check (may be null or unchecked)
  QImage view;                        // the 3D view (may be null: no picture)
  QString created;                    // the date and time printed in it
};

// The report's HTML; `image_src` is how it refers to the picture ("view.png"
// for a PDF's resource, a data: URI for an HTML file).
QString reportHtml(const ReportInput& input, const QString& image_src);

// Written atomically, as PDF when `path` ends in .pdf, else HTML (the picture
// inside it). Throws Error: no seam detected, an unwritable path.
void writeReport(const ReportInput& input, const QString& path);

}  // namespace seamline::app
