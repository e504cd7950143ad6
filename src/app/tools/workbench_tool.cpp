#include "app/tools/workbench_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QIcon>
#include <QMainWindow>
#include <QScrollArea>

namespace seamline::app {

WorkbenchTool::WorkbenchTool(const ToolContext& context) : QObject(context.window), context_(context) {}

QAction* WorkbenchTool::makeAction(const char* name, const QString& text, const QString& keys, const QString& icon,
                                   const QString& tip) {
  auto* a = icon.isEmpty() ? new QAction(text, context_.window) : new QAction(QIcon(icon), text, context_.window);
  a->setObjectName(name);
  if (!keys.isEmpty()) a->setShortcut(QKeySequence(keys));
  if (!tip.isEmpty()) a->setToolTip(tip);
  return a;
}

QDockWidget* WorkbenchTool::makeDock(const char* name, const QString& title, QWidget* widget, bool scrolled) {
  auto* d = new QDockWidget(title, context_.window);
  d->setObjectName(name);
  if (scrolled) {
    // Scrolled: the tools are many, and the window must fit a laptop's screen.
    auto* scroll = new QScrollArea(d);
    scroll->setWidget(widget);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    d->setWidget(scroll);
  } else {
    d->setWidget(widget);
  }
  return d;
}

void WorkbenchTool::present(QWidget* window) {
  window->show();
  window->raise();
  window->activateWindow();
}

}  // namespace seamline::app
