#pragma once
// A tool of the workbench: its actions (each defined here, once, with the menu
// and the place it belongs in), its docks, and what using it means (activate:
// its dock shown and raised, its dialog opened; deactivate: put away). The
// window is only the frame that lists the tools and places what they bring.
// The next tools (the Poses panel, the hand-eye dialog) plug in the same way.
#include <QList>
#include <QObject>
#include <QString>

class QAction;
class QDockWidget;
class QMainWindow;

namespace seamline::app {

class SceneView;
class Workbench;

struct ToolContext {
  Workbench* workbench = nullptr;
  SceneView* view = nullptr;
  QMainWindow* window = nullptr;
};

enum class MenuId { File, Edit, View, Detect, Tools, Help };

// Where an action goes. `order` sorts a menu (and the toolbar) across tools; a
// change of its tens digit puts a separator before the action.
struct ToolAction {
  QAction* action = nullptr;  // or a submenu's menuAction()
  MenuId menu = MenuId::Tools;
  int order = 0;
  int toolbar = -1;  // its order in the toolbar; -1: not there
};

// Where a dock goes: an area, and beside (tabbed) or below another dock.
struct ToolDock {
  QDockWidget* dock = nullptr;
  int area = 0;             // Qt::DockWidgetArea
  QString tab_with, below;  // object names of docks placed before it
  bool hidden = false;      // put away until its tool is used
};

class WorkbenchTool : public QObject {
  Q_OBJECT
 public:
  explicit WorkbenchTool(const ToolContext& context);
  virtual QList<ToolAction> actions() { return {}; }
  virtual QList<ToolDock> docks() { return {}; }
  virtual void activate() {}
  virtual void deactivate() {}

 protected:
  Workbench* workbench() const { return context_.workbench; }
  SceneView* view() const { return context_.view; }
  QMainWindow* window() const { return context_.window; }
  // An action of this tool: `name` is its object name (the tests find it by it).
  QAction* makeAction(const char* name, const QString& text, const QString& keys = QString(),
                      const QString& icon = QString(), const QString& tip = QString());
  // A dock for `widget` (in a scroll area when `scrolled`, for long panels).
  QDockWidget* makeDock(const char* name, const QString& title, QWidget* widget, bool scrolled = false);
  // A tool's non-modal dialog (or any window) shown in front, with the focus.
  static void present(QWidget* window);

 private:
  ToolContext context_;
};

}  // namespace seamline::app
