#include "app/tools/history_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QUndoView>

#include "app/workbench.h"

namespace seamline::app {

HistoryTool::HistoryTool(const ToolContext& context) : WorkbenchTool(context) {
  QUndoStack* stack = workbench()->session()->undoStack();
  undo_ = stack->createUndoAction(window(), tr("&Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  undo_->setObjectName("actionUndo");
  redo_ = stack->createRedoAction(window(), tr("&Redo"));
  // The platform's Redo keys, and Ctrl+Shift+Z where the platform has other ones:
  // the same sequence twice makes the shortcut ambiguous, and then no key works.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  if (!redoKeys.contains(QKeySequence("Ctrl+Shift+Z"))) redoKeys.prepend(QKeySequence("Ctrl+Shift+Z"));
  redo_->setShortcuts(redoKeys);
  redo_->setObjectName("actionRedo");
  auto* history = new QUndoView(stack, window());
  history->setEmptyLabel(tr("<opened>"));
  dock_ = makeDock("historyDock", tr("History"), history);
}

QList<ToolAction> HistoryTool::actions() { return {{undo_, MenuId::Edit, 10}, {redo_, MenuId::Edit, 11}}; }

QList<ToolDock> HistoryTool::docks() { return {{dock_, Qt::BottomDockWidgetArea, "logDock", {}}}; }

}  // namespace seamline::app
