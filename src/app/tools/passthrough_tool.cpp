#include "app/tools/passthrough_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>

#include <cmath>

#include "app/panels/passthrough_panel.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"

namespace seamline::app {

PassThroughTool::PassThroughTool(const ToolContext& context) : WorkbenchTool(context) {
  panel_ = new PassThroughPanel(window());
  dock_ = makeDock("passThroughDock", tr("Pass-through"), panel_);
  toggle_ = makeAction("actionPassThroughBox", tr("&Pass-through box"), "Ctrl+B", {},
                       tr("Set the pass-through limits with a box in the view"));
  toggle_->setCheckable(true);
  connect(toggle_, &QAction::toggled, this, [this](bool on) { on ? activate() : deactivate(); });
  connect(dock_, &QDockWidget::visibilityChanged, this, [this](bool) {
    if (!dock_->isVisible() && toggle_->isChecked()) toggle_->setChecked(false);
  });
  connect(view(), &SceneView::passThroughBoxChanged, this, [this](const Eigen::AlignedBox3d& b) {
    panel_->setBox(b);
    preview();
  });
  connect(panel_, &PassThroughPanel::boxEdited, this, [this](const Eigen::AlignedBox3d& b) {
    view()->setPassThroughBox(b);
    preview();
  });
  connect(panel_, &PassThroughPanel::maxRangeEdited, this, &PassThroughTool::preview);
  connect(panel_, &PassThroughPanel::fromParametersRequested, this, &PassThroughTool::fromParameters);
  connect(panel_, &PassThroughPanel::wholeCloudRequested, this, [this] {
    view()->setPassThroughBox(view()->cloudBounds());
    panel_->setBox(view()->passThroughBox());
    preview();
  });
  connect(panel_, &PassThroughPanel::applyRequested, this, [this] {
    Config config = workbench()->detection()->displayedConfig();
    config.edges.passthrough = panel_->params();
    workbench()->detection()->applyConfigNow(config);
  });
  connect(workbench()->session(), &Session::cloudChanged, this, [this] { toggle_->setChecked(false); });
}

QList<ToolAction> PassThroughTool::actions() { return {{toggle_, MenuId::Edit, 40}}; }

QList<ToolDock> PassThroughTool::docks() { return {{dock_, Qt::LeftDockWidgetArea, "parametersDock", {}, true}}; }

void PassThroughTool::activate() {
  if (!workbench()->session()->hasCloud()) {
    emit workbench()->notices()->status(tr("Open a cloud first"));
    QSignalBlocker block(toggle_);
    toggle_->setChecked(false);
    return;
  }
  QSignalBlocker block(toggle_);
  toggle_->setChecked(true);
  dock_->show();
  dock_->raise();
  fromParameters();
  view()->setPassThroughBoxVisible(true);
}

void PassThroughTool::deactivate() {
  QSignalBlocker block(toggle_);
  toggle_->setChecked(false);
  dock_->hide();
  view()->setPassThroughBoxVisible(false);
}

void PassThroughTool::preview() {
  std::size_t kept = 0;
  const std::vector<std::uint8_t> inside = workbench()->detection()->previewPassThrough(panel_->params(), &kept);
  view()->setInsideMask(&inside);
  const Session* s = workbench()->session();
  panel_->setKept(kept, s->hasCloud() ? s->cloud()->size() : 0);
}

// The box of the current parameters, with the cloud's extent where a limit is open.
void PassThroughTool::fromParameters() {
  const PassThroughParams& p = workbench()->detection()->displayedConfig().edges.passthrough;
  const Eigen::AlignedBox3d cloud = view()->cloudBounds();
  auto pick = [](double limit, double fallback) { return std::isfinite(limit) ? limit : fallback; };
  const Eigen::AlignedBox3d b(
      Eigen::Vector3d(pick(p.x.min, cloud.min().x()), pick(p.y.min, cloud.min().y()), pick(p.z.min, cloud.min().z())),
      Eigen::Vector3d(pick(p.x.max, cloud.max().x()), pick(p.y.max, cloud.max().y()), pick(p.z.max, cloud.max().z())));
  view()->setPassThroughBox(b);
  panel_->setBox(view()->passThroughBox());
  panel_->setMaxRange(p.max_range);
  preview();
}

}  // namespace seamline::app
