#include "app/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>

#include <algorithm>
#include <map>

#include "app/dialogs/calibration_dialog.h"
#include "app/input_guards.h"
#include "app/panels/inspector_panel.h"
#include "app/tools/calibration_tool.h"
#include "app/tools/capture_tool.h"
#include "app/tools/colour_seam_tool.h"
#include "app/tools/detection_tool.h"
#include "app/tools/document_tool.h"
#include "app/tools/hand_eye_tool.h"
#include "app/tools/help_tool.h"
#include "app/tools/history_tool.h"
#include "app/tools/jobs_tool.h"
#include "app/tools/line_edit_tool.h"
#include "app/tools/lines_tool.h"
#include "app/tools/log_tool.h"
#include "app/tools/passthrough_tool.h"
#include "app/tools/poses_tool.h"
#include "app/tools/report_tool.h"
#include "app/tools/torch_tool.h"
#include "app/tools/view_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "ui_main_window.h"

// The resources live in a static library: they must be registered by hand, and
// the macro only works outside a namespace.
static void initResources() { Q_INIT_RESOURCE(seamline); }

namespace seamline::app {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), ui_(std::make_unique<Ui::MainWindow>()), workbench_(std::make_unique<Workbench>()) {
  initResources();
  // Before the widgets exist: they are polished (and their wheel focus taken) when first shown.
  qApp->installEventFilter(new WheelGuard(this));
  qApp->installEventFilter(new UndoGuard(this));
  ui_->setupUi(this);
  setWindowIcon(QIcon(":/seamline.svg"));
  setAcceptDrops(true);
  view_ = new SceneView(workbench_->session(), this);
  setCentralWidget(view_);
  status_ = new QLabel(tr("Open a cloud to begin (File > Open cloud, or drop a file here)"), this);
  statusBar()->addWidget(status_, 1);
  createTools();
  placeActions();
  placeDocks();
  Notices* notices = workbench_->notices();
  connect(notices, &Notices::error, this, &MainWindow::showError);
  connect(notices, &Notices::status, status_, &QLabel::setText);
  connect(view_, &SceneView::statusMessage, status_, &QLabel::setText);
  connect(workbench_->jobs(), &JobGate::refused, this, [this](JobKind, const QString& busy) {
    showError(tr("Busy"), tr("Wait for \"%1\" to finish, or cancel it.").arg(busy));
  });
  Session* s = workbench_->session();
  connect(s, &Session::modifiedChanged, this, &MainWindow::updateTitle);
  connect(s, &Session::filePathChanged, this, &MainWindow::updateTitle);
  updateTitle();
}

MainWindow::~MainWindow() {
  // The tools, their panels, the view and the dialogs read the workbench's session
  // until they are gone, and QWidget's destructor would delete them only after the
  // members, the workbench among them (the lines table asked its freed session
  // for its row count while being hidden: found by ASan). So they go first, and
  // nothing of the workbench's reaches this window while it is taken down. The
  // dialogs use the view in their destructors: before it.
  QObject::disconnect(workbench_.get(), nullptr, this, nullptr);
  QObject::disconnect(workbench_->session(), nullptr, this, nullptr);
  QObject::disconnect(workbench_->notices(), nullptr, this, nullptr);
  qDeleteAll(findChildren<QDialog*>(QString(), Qt::FindDirectChildrenOnly));
  for (auto it = tools_.rbegin(); it != tools_.rend(); ++it) delete *it;
  tools_.clear();
  qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

// The tools, in the order their actions and docks are placed.
void MainWindow::createTools() {
  const ToolContext c{workbench_.get(), view_, this};
  tools_ = {new DocumentTool(c), new CaptureTool(c),   new LinesTool(c),    new CalibrationTool(c),
            new HandEyeTool(c),  new HistoryTool(c),   new LineEditTool(c), new PassThroughTool(c),
            new ViewTool(c),     new DetectionTool(c), new JobsTool(c),     new ColourSeamTool(c),
            new LogTool(c),      new PosesTool(c),     new TorchTool(c),    new ReportTool(c),
            new HelpTool(c)};
}

void MainWindow::placeActions() {
  const std::map<MenuId, QMenu*> menus = {{MenuId::File, ui_->menuFile},   {MenuId::Edit, ui_->menuEdit},
                                          {MenuId::View, ui_->menuView},   {MenuId::Detect, ui_->menuDetect},
                                          {MenuId::Tools, ui_->menuTools}, {MenuId::Help, ui_->menuHelp}};
  std::vector<ToolAction> all;
  for (WorkbenchTool* t : tools_)
    for (const ToolAction& a : t->actions()) all.push_back(a);
  std::stable_sort(all.begin(), all.end(), [](const ToolAction& a, const ToolAction& b) { return a.order < b.order; });
  QAction* panels = ui_->menuPanels->menuAction();
  ui_->menuView->removeAction(panels);
  std::map<MenuId, int> last;
  for (const ToolAction& a : all) {
    if (a.order < 0) continue;
    QMenu* menu = menus.at(a.menu);
    if (last.count(a.menu) && last[a.menu] / 10 != a.order / 10) menu->addSeparator();
    last[a.menu] = a.order;
    menu->addAction(a.action);
  }
  ui_->menuView->addSeparator();
  ui_->menuView->addAction(panels);  // the frame's own: the docks' toggles, below
  std::stable_sort(all.begin(), all.end(),
                   [](const ToolAction& a, const ToolAction& b) { return a.toolbar < b.toolbar; });
  int previous = -1;
  for (const ToolAction& a : all) {
    if (a.toolbar < 0) continue;
    if (previous >= 0 && previous / 10 != a.toolbar / 10) ui_->toolbar->addSeparator();
    previous = a.toolbar;
    ui_->toolbar->addAction(a.action);
  }
}

void MainWindow::placeDocks() {
  std::vector<ToolDock> docks;
  for (WorkbenchTool* t : tools_)
    for (const ToolDock& d : t->docks()) docks.push_back(d);
  // All in their areas first: a dock is tabbed with or split under one another tool brought.
  for (const ToolDock& d : docks) {
    addDockWidget(static_cast<Qt::DockWidgetArea>(d.area), d.dock);
    ui_->menuPanels->addAction(d.dock->toggleViewAction());
  }
  auto dock = [this](const QString& name) { return findChild<QDockWidget*>(name); };
  for (const ToolDock& d : docks) {
    if (!d.below.isEmpty()) splitDockWidget(dock(d.below), d.dock, Qt::Vertical);
    if (!d.tab_with.isEmpty()) tabifyDockWidget(dock(d.tab_with), d.dock);
    if (d.hidden) d.dock->hide();
  }
  // The panels an operator starts with in front, at sizes that fit the window.
  for (const char* front : {"parametersDock", "linesDock", "logDock"})
    if (auto* d = dock(front)) d->raise();
  resizeDocks({dock("logDock")}, {130}, Qt::Vertical);
  resizeDocks({dock("parametersDock"), dock("linesDock")}, {350, 400}, Qt::Horizontal);
  resizeDocks({dock("linesDock"), dock("inspectorDock")}, {330, 420}, Qt::Vertical);
}

QAction* MainWindow::action(const QString& name) const { return findChild<QAction*>(name); }

ParametersPanel* MainWindow::parametersPanel() { return tool<DetectionTool>()->panel(); }
LinesPanel* MainWindow::linesPanel() { return tool<LinesTool>()->panel(); }
LogPanel* MainWindow::logPanel() { return tool<LogTool>()->panel(); }
InspectorPanel* MainWindow::inspector() { return tool<LineEditTool>()->panel(); }
PassThroughPanel* MainWindow::passThroughPanel() { return tool<PassThroughTool>()->panel(); }
ColourPanel* MainWindow::colourPanel() { return tool<ColourSeamTool>()->panel(); }
ColourSeamTool* MainWindow::colourTool() { return tool<ColourSeamTool>(); }
CalibrationDialog* MainWindow::calibrationDialog() { return tool<CalibrationTool>()->dialog(); }
DocumentTool* MainWindow::documents() { return tool<DocumentTool>(); }

QString MainWindow::statusText() const { return status_->text(); }

void MainWindow::setInteractiveErrors(bool on) {
  interactive_errors_ = on;
  tool<DocumentTool>()->setInteractive(on);
}

void MainWindow::showError(const QString& title, const QString& message) {
  last_error_ = title + ": " + message;
  status_->setText(last_error_);
  if (!interactive_errors_) return;
  // Not exec(): the window (and a running job) carry on while the box is open.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName("errorBox");
  box->open();
}

void MainWindow::updateTitle() { setWindowTitle(workbench_->session()->displayName() + " - Seamline"); }

void MainWindow::restoreWorkspace() {
  keep_workspace_ = true;
  QSettings settings;
  const QByteArray geometry = settings.value("window/geometry").toByteArray();
  if (geometry.isEmpty() || !restoreGeometry(geometry)) {
    // The first start: most of the screen, so the inspector's tools fit without scrolling.
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
      const QRect free = screen->availableGeometry();
      resize(std::max(width(), free.width() * 9 / 10), std::max(height(), free.height() * 9 / 10));
      move(free.center() - rect().center());
    }
  }
  restoreState(settings.value("window/state").toByteArray());
}

void MainWindow::saveWorkspace() {
  if (!keep_workspace_) return;
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!tool<DocumentTool>()->maybeSave()) {
    event->ignore();
    return;
  }
  saveWorkspace();
  workbench_->cancel();  // the gate joins the worker when the workbench goes
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  tool<DocumentTool>()->openPaths(paths);
}

}  // namespace seamline::app
