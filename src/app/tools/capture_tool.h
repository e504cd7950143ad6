#pragma once
// File > Capture: the capture dialog (created on first use, kept while the
// window lives), beside the window; its log lines go to the Log.
#include "app/tools/workbench_tool.h"

namespace seamline::app {

class CaptureDialog;

class CaptureTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit CaptureTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  void activate() override;
  void deactivate() override;
  CaptureDialog* dialog();

 private:
  QAction* open_ = nullptr;
  CaptureDialog* dialog_ = nullptr;
};

}  // namespace seamline::app
