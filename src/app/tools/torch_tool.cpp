#include "app/tools/torch_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QPushButton>

#include <cmath>

#include "app/commands/set_weld_settings_command.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/main_window.h"
#include "app/panels/lines_model.h"
#include "app/panels/lines_panel.h"
#include "app/panels/torch_box.h"
#include "app/seam_paths.h"
#include "app/view/scene_view.h"
#include "app/view/torch_actor.h"
#include "app/workbench.h"
#include "core/progress.h"

namespace seamline::app {

TorchTool::TorchTool(const ToolContext& context) : WorkbenchTool(context) {
  Session* s = workbench()->session();
  box_ = new TorchBox(window());
  dock_ = makeDock("torchDock", tr("Torch"), box_, true);
  actor_ = std::make_unique<TorchActor>(view()->renderer());
  // Drawn while the panel is shown: the torch is the panel's picture, not the view's.
  actor_->setVisible(false);
  connect(dock_, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    actor_->setVisible(shown);
    view()->requestRender();
  });
  check_action_ = makeAction("actionCheckClearance", tr("Check torch &clearance"), QString(), QString(),
                             tr("How near the torch comes to the part along the kept seams"));
  connect(check_action_, &QAction::triggered, this, [this] {
    activate();
    checkClearance();
  });
  connect(box_, &TorchBox::checkRequested, this, &TorchTool::checkClearance);
  connect(box_, &TorchBox::applyRequested, this, &TorchTool::applySuggestion);
  connect(box_, &TorchBox::poseChosen, this, &TorchTool::showPose);
  // A re-check waits for a pause: one drag of a line end is many changes.
  recheck_.setSingleShot(true);
  recheck_.setInterval(300);
  connect(&recheck_, &QTimer::timeout, this, [this] {
    if (!checkClearance()) recheck_.start(1000);  // another job runs: later
  });
  for (auto signal : {&Session::linesChanged, &Session::pathsChanged, &Session::weldChanged, &Session::cloudChanged,
                      &Session::detectionChanged})
    connect(s, signal, this, &TorchTool::refresh);
  connect(s, &Session::selectionChanged, this, &TorchTool::show);
  connect(s, &Session::pathSelectionChanged, this, &TorchTool::show);
  // Once every tool exists (the lines table is another tool's).
  QTimer::singleShot(0, this, &TorchTool::refresh);
}

TorchTool::~TorchTool() = default;

QList<ToolAction> TorchTool::actions() { return {{check_action_, MenuId::Tools, 40, -1}}; }

QList<ToolDock> TorchTool::docks() { return {{dock_, Qt::RightDockWidgetArea, "posesDock", {}, true}}; }

void TorchTool::activate() {
  dock_->show();
  dock_->raise();
}

int TorchTool::shownSeam() const {
  const Session* s = workbench()->session();
  for (int uid : s->selection())
    if (check_.find(uid)) return uid;
  for (int id : s->pathSelection())
    if (check_.find(pathSeamKey(id))) return pathSeamKey(id);
  for (const auto& seam : check_.seams)
    if (!seam.poses.empty()) return seam.uid;
  return check_.seams.empty() ? -1 : check_.seams.front().uid;
}

void TorchTool::refresh() {
  Session* s = workbench()->session();
  ++generation_;
  check_ = torchPoses(s->lines(), s->paths(), s->weld());
  if (wanted_ && s->hasCloud()) recheck_.start();
  show();
}

bool TorchTool::checkClearance() {
  Session* s = workbench()->session();
  JobGate* gate = workbench()->jobs();
  if (!s->hasCloud() || check_.seams.empty()) {
    box_->showSeam(nullptr, 0, {}, tr("Nothing to check: no kept seam."));
    return true;
  }
  if (gate->busy()) {
    box_->showSeam(nullptr, 0, {}, tr("Wait for \"%1\" to finish, or cancel it.").arg(gate->title()));
    return false;
  }
  wanted_ = true;
  recheck_.stop();
  auto result = std::make_shared<TorchCheck>();
  const int generation = generation_;
  box_->setChecking(true);
  return gate->start(
      JobKind::Clearance, tr("Check the torch clearance"),
      [cloud = s->cloud(), lines = s->lines(), paths = s->paths(), weld = s->weld(), torch = s->config().torch,
       result](Progress& progress) { *result = checkTorchClearance(*cloud, lines, paths, weld, torch, &progress); },
      [this, result, generation](const JobOutcome& outcome) {
        box_->setChecking(false);
        if (!outcome.ok()) {
          if (outcome.status == JobOutcome::Status::Failed)
            emit workbench()->notices()->error(tr("Cannot check the torch clearance"), outcome.error);
          return;
        }
        if (generation != generation_) {  // the seams changed meanwhile: their check comes next
          recheck_.start();
          return;
        }
        check_ = std::move(*result);
        int flagged = 0;
        for (const auto& seam : check_.seams) flagged += !seam.clearance.flagged.empty();
        workbench()->notices()->info(tr("Torch clearance: %1 of %2 seams with poses nearer than %3 mm (%4 ms)")
                                         .arg(flagged)
                                         .arg(check_.seams.size())
                                         .arg(check_.clearance * 1000, 0, 'f', 1)
                                         .arg(outcome.ms, 0, 'f', 0));
        show();
      });
}

bool TorchTool::applySuggestion() {
  Session* s = workbench()->session();
  const SeamTorch* seam = check_.find(shownSeam());
  if (!seam || !seam->checked || !seam->clearance.suggested) return false;
  WeldSettings after = s->weld();
  after.seams[seam->uid] = suggestedSettings(after, *seam);
  s->undoStack()->push(new SetWeldSettingsCommand(s, after,
                                                  tr("Torch angles of %1 %2 to clear the part")
                                                      .arg(seam->uid >= kPathSeamKeyBase ? tr("path") : tr("line"),
                                                           QString::fromStdString(seamLabel(seam->uid, s->paths())))));
  return true;
}

void TorchTool::show() {
  const int uid = shownSeam();
  const SeamTorch* seam = check_.find(uid);
  box_->showSeam(seam, check_.clearance, QString::fromStdString(seamLabel(uid, workbench()->session()->paths())),
                 check_.seams.empty() ? tr("No kept seam.") : QString());
  showPose(box_->pose());
  updateTable();
}

void TorchTool::showPose(int index) {
  Session* s = workbench()->session();
  const SeamTorch* seam = check_.find(shownSeam());
  actor_->show(seam, index, s->config().torch);
  view()->requestRender();
  if (!seam || seam->poses.empty()) {
    box_->setPoseText(QString());
    return;
  }
  const auto& pose = seam->poses[static_cast<std::size_t>(std::clamp(index, 0, int(seam->poses.size()) - 1))];
  // In the frame the program is written in: the robot's once a calibration is applied.
  const std::optional<SimilarityTransform> robot = s->exportTransform(true);
  const Eigen::Vector3d p = (robot ? robot->apply(pose.position) : pose.position) * 1000;
  QString text = tr("Pose %1 of %2 (%3): %4, %5, %6 mm in the %7 frame")
                     .arg(index + 1)
                     .arg(seam->poses.size())
                     .arg(poses::poseKindName(pose.kind))
                     .arg(p.x(), 0, 'f', 1)
                     .arg(p.y(), 0, 'f', 1)
                     .arg(p.z(), 0, 'f', 1)
                     .arg(robot ? tr("robot") : tr("sensor"));
  if (seam->checked) {
    const double d =
        seam->clearance.distance[static_cast<std::size_t>(std::clamp(index, 0, int(seam->poses.size()) - 1))];
    text += tr("; nearest %1")
                .arg(std::isinf(d) ? tr("beyond %1 mm").arg(seam->clearance.reach * 1000, 0, 'f', 0)
                                   : QString::number(d * 1000, 'f', 1) + " mm");
  }
  box_->setPoseText(text);
}

void TorchTool::updateTable() {
  auto* main = qobject_cast<MainWindow*>(window());
  LinesPanel* lines = main ? main->linesPanel() : nullptr;
  if (!lines) return;
  std::map<int, ClearanceCell> cells;
  for (const auto& seam : check_.seams) {
    if (!seam.checked && seam.error.empty()) continue;
    ClearanceCell c;
    c.text = clearanceSummary(seam, check_.clearance);
    c.tip = seam.error.empty() ? suggestionText(seam) : QString::fromStdString(seam.error);
    c.flagged = seam.checked && !seam.clearance.flagged.empty();
    c.nearest_m = seam.checked ? seam.clearance.nearest : 1e30;
    cells[seam.uid] = c;
  }
  lines->model()->setClearance(std::move(cells));
}

}  // namespace seamline::app
