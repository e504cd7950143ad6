#include "app/tools/line_edit_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QVBoxLayout>

#include "app/panels/inspector_panel.h"
#include "app/panels/path_box.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "edit/line_ops.h"

namespace seamline::app {

LineEditTool::LineEditTool(const ToolContext& context) : WorkbenchTool(context) {
  LineEdits* edits = workbench()->edits();
  Session* s = workbench()->session();
  panel_ = new InspectorPanel(workbench(), window());
  // The selected paths' tools, under the line's summary.
  if (auto* layout = qobject_cast<QVBoxLayout*>(panel_->layout()))
    layout->insertWidget(1, new PathBox(workbench(), panel_));
  dock_ = makeDock("inspectorDock", tr("Inspector"), panel_, true);
  int order = 20;
  for (QAction* a : panel_->toolActions()) actions_ << ToolAction{a, MenuId::Edit, order++};
  QAction* remove = makeAction("actionDeleteLines", tr("&Delete lines"), {}, {},
                               tr("Delete the selected lines and paths (undoable)"));
  remove->setShortcut(QKeySequence::Delete);
  PathEdits* paths = workbench()->pathEdits();
  connect(remove, &QAction::triggered, this, [edits, paths, s] {
    const auto uids = s->selection();
    const auto ids = s->pathSelection();
    // Lines and paths together: one undo step.
    const bool both = !uids.empty() && !ids.empty();
    if (both) s->undoStack()->beginMacro(tr("Delete %1 line(s) and %2 path(s)").arg(uids.size()).arg(ids.size()));
    if (!uids.empty()) edits->apply([&](const edit::LineSet& set) { return edit::remove(set, uids); });
    if (!ids.empty()) paths->remove(ids);
    if (both) s->undoStack()->endMacro();
  });
  QAction* add = makeAction("actionAddLine", tr("&Add line (two points)"), "Ctrl+Shift+A");
  connect(add, &QAction::triggered, view(), &SceneView::startAddLine);
  QAction* all = makeAction("actionSelectAllLines", tr("Select &all lines"));
  all->setShortcut(QKeySequence::SelectAll);
  connect(all, &QAction::triggered, this, [s] {
    std::vector<int> uids;
    for (const auto& l : s->lines().lines()) uids.push_back(l.uid);
    s->setPathSelection({});
    s->setSelection(uids);
  });
  actions_ << ToolAction{remove, MenuId::Edit, 30} << ToolAction{add, MenuId::Edit, 31}
           << ToolAction{all, MenuId::Edit, 32};
  // What the hand does in the view.
  connect(view(), &SceneView::pointPicked, panel_, &InspectorPanel::setPickedPoint);
  connect(view(), &SceneView::editFinished, this,
          [edits](const edit::LineEdit& e) { edits->apply([&](const edit::LineSet&) { return e; }); });
  connect(view(), &SceneView::lineDrawn, this, [edits](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
    edits->apply([&](const edit::LineSet& set) { return edit::addLine(set, p0, p1); });
  });
  connect(panel_, &InspectorPanel::addLineRequested, view(), &SceneView::startAddLine);
}

QList<ToolDock> LineEditTool::docks() { return {{dock_, Qt::RightDockWidgetArea, {}, "linesDock"}}; }

void LineEditTool::activate() {
  dock_->show();
  dock_->raise();
}

}  // namespace seamline::app
