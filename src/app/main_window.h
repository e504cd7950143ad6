#pragma once
// The main window: menus, toolbar, docks and status bar, wired to the
// workbench (what the operator asks for) and the session (what is shown).
// No algorithm and no VTK lives here.
#include <QMainWindow>

#include <memory>

namespace Ui {
class MainWindow;
}
class QLabel;
class QProgressBar;
class QToolButton;
class QComboBox;

namespace seamline::app {

class Workbench;
class SceneView;
class ParametersPanel;
class LinesPanel;
class LogPanel;
class InspectorPanel;
class PassThroughPanel;
class ColourPanel;
class ColourTool;
class CalibrationDialog;
class Autosave;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Workbench* workbench() { return workbench_.get(); }
  SceneView* view() { return view_; }
  ParametersPanel* parametersPanel() { return parameters_; }
  LinesPanel* linesPanel() { return lines_; }
  LogPanel* logPanel() { return log_; }
  InspectorPanel* inspector() { return inspector_; }
  PassThroughPanel* passThroughPanel() { return pass_through_; }
  ColourPanel* colourPanel() { return colour_panel_; }
  ColourTool* colourTool() { return colour_tool_; }
  // The calibration dialog, created on first use (Tools > Calibration).
  CalibrationDialog* calibrationDialog();
  Autosave* autosave() { return autosave_.get(); }
  // After a crash: offers the newest recovery file of a process that is gone (a
  // question box); true when one was opened. The others are removed when refused.
  bool offerRecovery();
  Ui::MainWindow* ui() { return ui_.get(); }
  QString statusText() const;

  // Errors appear in a message box that does not block (open(), not exec());
  // off for --screenshot, where they go to stderr and the exit status.
  void setInteractiveErrors(bool on) { interactive_errors_ = on; }
  // The last error shown, for --screenshot and the tests.
  QString lastError() const { return last_error_; }

  // The window's size and place and the docks' layout as the operator left them
  // (the first start: most of the screen); kept again when the window closes. Not
  // for --screenshot, whose pictures must not depend on a user's layout.
  void restoreWorkspace();
  void saveWorkspace();

  // Asks to save unsaved changes; false when the operator cancels.
  bool maybeSave();
  bool saveSessionAs();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createDocks();
  void connectActions();
  void connectWorkbench();
  void connectPassThrough();
  void openPaths(const QStringList& paths);
  void showError(const QString& title, const QString& message);
  void updateTitle();
  void updateActions();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();

  std::unique_ptr<Ui::MainWindow> ui_;
  std::unique_ptr<Workbench> workbench_;
  std::unique_ptr<Autosave> autosave_;
  SceneView* view_ = nullptr;
  ParametersPanel* parameters_ = nullptr;
  LinesPanel* lines_ = nullptr;
  LogPanel* log_ = nullptr;
  InspectorPanel* inspector_ = nullptr;
  PassThroughPanel* pass_through_ = nullptr;
  ColourPanel* colour_panel_ = nullptr;
  ColourTool* colour_tool_ = nullptr;
  CalibrationDialog* calibration_dialog_ = nullptr;
  QLabel* status_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
  QComboBox* colour_ = nullptr;
  bool interactive_errors_ = true;
  bool keep_workspace_ = false;
  QString last_error_;
};

}  // namespace seamline::app
