#include "app/tools/detection_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMainWindow>

#include "app/panels/parameters_panel.h"
#include "app/workbench.h"

namespace seamline::app {

DetectionTool::DetectionTool(const ToolContext& context) : WorkbenchTool(context) {
  DetectionJobs* jobs = workbench()->detection();
  detect_ = makeAction("actionDetect", tr("&Detect seams"), "Ctrl+D", ":/icons/detect.svg",
                       tr("Find the seams of the cloud with the current parameters"));
  connect(detect_, &QAction::triggered, jobs, &DetectionJobs::detect);
  panel_ = new ParametersPanel(window());
  dock_ = makeDock("parametersDock", tr("Parameters"), panel_);
  dock_->setMinimumWidth(280);
  connect(jobs, &DetectionJobs::displayedConfigChanged, this,
          [this, jobs] { panel_->setConfig(jobs->displayedConfig()); });
  connect(jobs, &DetectionJobs::configRejected, this, [this] {
    emit workbench()->notices()->status(tr("The change was not applied: see the log. The previous result stays."));
  });
  connect(panel_, &ParametersPanel::configEdited, jobs, &DetectionJobs::requestConfig);
  connect(panel_, &ParametersPanel::resetRequested, jobs, &DetectionJobs::resetConfig);
  connect(panel_, &ParametersPanel::loadRequested, this, [this, jobs] {
    const QString file = QFileDialog::getOpenFileName(window(), tr("Load configuration"), QString(),
                                                      tr("Configuration (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty()) jobs->loadConfigFile(file);
  });
  connect(panel_, &ParametersPanel::saveRequested, this, [this, jobs] {
    const QString file = QFileDialog::getSaveFileName(window(), tr("Save configuration"), "seamline.yaml",
                                                      tr("Configuration (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty()) jobs->saveConfigFile(file);
  });
  Session* s = workbench()->session();
  connect(s, &Session::cloudChanged, this, [this, s] { detect_->setEnabled(s->hasCloud()); });
  detect_->setEnabled(false);
}

QList<ToolAction> DetectionTool::actions() { return {{detect_, MenuId::Detect, 10, 20}}; }

QList<ToolDock> DetectionTool::docks() { return {{dock_, Qt::LeftDockWidgetArea, {}, {}}}; }

void DetectionTool::activate() {
  dock_->show();
  dock_->raise();
}

}  // namespace seamline::app
