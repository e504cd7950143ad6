#pragma once
// Tools > Hand-eye calibration: the dialog of the camera on the flange (or a
// fixed camera seen from the flange's target), from pose pairs or chessboard
// images; its result applied to the session is one undo step.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class HandEyeDialog;

class HandEyeTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit HandEyeTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  void activate() override;
  void deactivate() override;
  // Created on first use.
  HandEyeDialog* dialog();

 private:
  QAction* open_ = nullptr;
  HandEyeDialog* dialog_ = nullptr;
};

}  // namespace seamline::app
