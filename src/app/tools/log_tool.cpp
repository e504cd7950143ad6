#include "app/tools/log_tool.h"

#include <QDockWidget>
#include <QMainWindow>

#include "app/panels/log_panel.h"
#include "app/workbench.h"

namespace seamline::app {

LogTool::LogTool(const ToolContext& context) : WorkbenchTool(context) {
  panel_ = new LogPanel(window());
  dock_ = makeDock("logDock", tr("Log"), panel_);
  connect(workbench()->notices(), &Notices::logMessage, panel_, &LogPanel::append);
}

QList<ToolDock> LogTool::docks() { return {{dock_, Qt::BottomDockWidgetArea, {}, {}}}; }

}  // namespace seamline::app
