#include "app/tools/calibration_tool.h"

#include <QAction>
#include <QFileDialog>
#include <QMainWindow>

#include "app/dialogs/calibration_dialog.h"
#include "app/workbench.h"

namespace seamline::app {

CalibrationTool::CalibrationTool(const ToolContext& context) : WorkbenchTool(context) {
  CalibrationJobs* jobs = workbench()->calibration();
  open_ = makeAction("actionCalibration", tr("C&alibration..."), {}, ":/icons/calibration.svg",
                     tr("Compute the sensor-to-robot calibration from control point pairs"));
  connect(open_, &QAction::triggered, this, &CalibrationTool::activate);
  load_ = makeAction("actionLoadCalibration", tr("Load &calibration..."), {}, ":/icons/calibration.svg",
                     tr("Load a sensor-to-robot calibration (YAML from seamline-cli calibrate)"));
  connect(load_, &QAction::triggered, this, [this, jobs] {
    const QString file = QFileDialog::getOpenFileName(window(), tr("Load calibration"), QString(),
                                                      tr("Calibration (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty()) jobs->load(file);
  });
  clear_ = makeAction("actionClearCalibration", tr("Clear calibration"), {}, {},
                      tr("Forget the calibration: exports in the sensor frame only"));
  connect(clear_, &QAction::triggered, jobs, &CalibrationJobs::clear);
  Session* s = workbench()->session();
  connect(s, &Session::calibrationChanged, this, [this, s] { clear_->setEnabled(s->calibration().has_value()); });
  clear_->setEnabled(false);
}

QList<ToolAction> CalibrationTool::actions() {
  return {{load_, MenuId::File, 40}, {clear_, MenuId::File, 41}, {open_, MenuId::Tools, 20}};
}

CalibrationDialog* CalibrationTool::dialog() {
  if (!dialog_) dialog_ = new CalibrationDialog(workbench(), view(), window());
  return dialog_;
}

void CalibrationTool::activate() { present(dialog()); }

void CalibrationTool::deactivate() {
  if (dialog_) dialog_->close();
}

}  // namespace seamline::app
