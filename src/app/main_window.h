#pragma once
// The main window: the frame that lists the workbench's tools (tools/) and
// places what they bring: their actions in the menus and the toolbar, their
// docks; the 3D view in the middle; the status line and the error boxes. No
// algorithm and no VTK lives here, and no action is defined here.
#include <QMainWindow>

#include <memory>
#include <vector>

#include "app/tools/workbench_tool.h"

namespace Ui {
class MainWindow;
}
class QLabel;

namespace seamline::app {

class Workbench;
class SceneView;
class ParametersPanel;
class LinesPanel;
class LogPanel;
class InspectorPanel;
class PassThroughPanel;
class ColourPanel;
class ColourSeamTool;
class CalibrationDialog;
class DocumentTool;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Workbench* workbench() { return workbench_.get(); }
  SceneView* view() { return view_; }
  // The tool of type T (every tool is listed once).
  template <class T> T* tool() const {
    for (WorkbenchTool* t : tools_)
      if (auto* found = qobject_cast<T*>(t)) return found;
    return nullptr;
  }
  // An action of a tool, by its object name ("actionDetect"); null when none has it.
  QAction* action(const QString& name) const;
  // The tools' panels, for the tests.
  ParametersPanel* parametersPanel();
  LinesPanel* linesPanel();
  LogPanel* logPanel();
  InspectorPanel* inspector();
  PassThroughPanel* passThroughPanel();
  ColourPanel* colourPanel();
  ColourSeamTool* colourTool();
  CalibrationDialog* calibrationDialog();
  DocumentTool* documents();
  Ui::MainWindow* ui() { return ui_.get(); }
  QString statusText() const;

  // Errors appear in a message box that does not block (open(), not exec()), and
  // questions are asked; both off for --screenshot, where errors go to stderr
  // and the exit status.
  void setInteractiveErrors(bool on);
  // The last error shown, for --screenshot and the tests.
  QString lastError() const { return last_error_; }

  // The window's size and place and the docks' layout as the operator left them
  // (the first start: most of the screen); kept again when the window closes. Not
  // for --screenshot, whose pictures must not depend on a user's layout.
  void restoreWorkspace();
  void saveWorkspace();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createTools();
  void placeActions();
  void placeDocks();
  void showError(const QString& title, const QString& message);
  void updateTitle();

  std::unique_ptr<Ui::MainWindow> ui_;
  std::unique_ptr<Workbench> workbench_;
  SceneView* view_ = nullptr;
  std::vector<WorkbenchTool*> tools_;  // children of this window, in menu order
  QLabel* status_ = nullptr;
  bool interactive_errors_ = true;
  bool keep_workspace_ = false;
  QString last_error_;
};

}  // namespace seamline::app
