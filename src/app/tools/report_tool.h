#pragma once
// File > Export report: the part's record (app/part_report.h) as PDF or HTML,
// with the lines table's seams, the calibration, the torch settings and the
// last clearance check, and a picture of the 3D view.
#include <QString>

#include "app/tools/workbench_tool.h"

namespace seamline::app {

class ReportTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit ReportTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  // Writes the report; false with the reason shown to the operator.
  bool exportReport(const QString& path);

 private:
  QAction* export_ = nullptr;
};

}  // namespace seamline::app
