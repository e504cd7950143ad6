#pragma once
// Tools > Calibration (the dialog: control points, Horn's method, the residual
// table), File > Load calibration and Clear calibration; each change of the
// session's calibration is one undo step.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class CalibrationDialog;

class CalibrationTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit CalibrationTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  void activate() override;
  void deactivate() override;
  // Created on first use.
  CalibrationDialog* dialog();

 private:
  QAction *open_ = nullptr, *load_ = nullptr, *clear_ = nullptr;
  CalibrationDialog* dialog_ = nullptr;
};

}  // namespace seamline::app
