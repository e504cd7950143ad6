#include "app/main_window.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDateTime>
#include <QDialog>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTimer>
#include <QToolButton>
#include <QUndoView>

#include <algorithm>

#include "app/autosave.h"
#include "app/colour_tool.h"
#include "app/dialogs/calibration_dialog.h"
#include "app/dialogs/capture_dialog.h"
#include "app/dialogs/export_dialog.h"
#include "app/dialogs/help_dialogs.h"
#include "app/input_guards.h"
#include "app/panels/colour_panel.h"
#include "app/panels/inspector_panel.h"
#include "app/panels/lines_panel.h"
#include "app/panels/log_panel.h"
#include "app/panels/parameters_panel.h"
#include "app/panels/passthrough_panel.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "edit/line_ops.h"
#include "ui_main_window.h"

// The resources live in a static library: they must be registered by hand, and
// the macro only works outside a namespace.
static void initResources() { Q_INIT_RESOURCE(seamline); }

namespace seamline::app {

namespace {
const char* kRecent = "recentFiles";
constexpr int kMaxRecent = 8;
const QString kCloudFilter = QObject::tr("Point clouds (*.pcd *.ply *.xyz *.txt *.asc *.pts *.csv);;All files (*)");
const QString kSessionFilter = QObject::tr("Seamline sessions (*.seamline);;All files (*)");
}  // namespace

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
  createDocks();

  status_ = new QLabel(tr("Open a cloud to begin (File > Open cloud, or drop a file here)"), this);
  statusBar()->addWidget(status_, 1);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMinimumWidth(220);
  progress_->setMaximumWidth(320);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_ = new QToolButton(this);
  cancel_->setDefaultAction(ui_->actionCancel);
  cancel_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);

  colour_ = new QComboBox(this);
  colour_->addItems({tr("RGB"), tr("Height"), tr("Plane")});
  colour_->setToolTip(tr("Colour the cloud by its RGB, by height above the largest plane, or by plane"));
  ui_->toolbar->addSeparator();
  ui_->toolbar->addWidget(new QLabel(tr(" Colour "), this));
  ui_->toolbar->addWidget(colour_);

  connectActions();
  connectWorkbench();
  connectPassThrough();
  colour_tool_ = new ColourTool(workbench_.get(), view_, colour_panel_, findChild<QDockWidget*>("colourDock"),
                                ui_->actionColourSeam, this);
  connect(ui_->actionExtractSeam, &QAction::triggered, this,
          [this] { workbench_->extractSeam(colour_panel_->params()); });
  connect(ui_->actionExportPath, &QAction::triggered, colour_tool_, &ColourTool::exportPath);
  connect(ui_->actionCalibration, &QAction::triggered, this, [this] {
    CalibrationDialog* d = calibrationDialog();
    d->show();
    d->raise();
    d->activateWindow();
  });
  autosave_ = std::make_unique<Autosave>(workbench_.get());
  autosave_->beforeSave = [this] { workbench_->session()->setCamera(view_->cameraState()); };
  rebuildRecentMenu();
  updateTitle();
  updateActions();
}

MainWindow::~MainWindow() {
  // The panels, the view and the dialogs read the workbench's session until they
  // are gone, and QWidget's destructor would delete them only after the members,
  // the workbench among them (the lines table asked its freed session for its
  // row count while being hidden: found by ASan). So they go first, and nothing
  // of the workbench's reaches this window's slots while it is taken down.
  // The dialogs and the colour tool use the view in their destructors: before it.
  autosave_.reset();
  QObject::disconnect(workbench_.get(), nullptr, this, nullptr);
  QObject::disconnect(workbench_->session(), nullptr, this, nullptr);
  qDeleteAll(findChildren<QDialog*>(QString(), Qt::FindDirectChildrenOnly));
  delete colour_tool_;
  colour_tool_ = nullptr;
  qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

CalibrationDialog* MainWindow::calibrationDialog() {
  if (!calibration_dialog_) calibration_dialog_ = new CalibrationDialog(workbench_.get(), view_, this);
  return calibration_dialog_;
}

QString MainWindow::statusText() const { return status_->text(); }

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(widget);
    addDockWidget(area, d);
    ui_->menuPanels->addAction(d->toggleViewAction());
    return d;
  };
  parameters_ = new ParametersPanel(this);
  dock(tr("Parameters"), "parametersDock", parameters_, Qt::LeftDockWidgetArea)->setMinimumWidth(280);
  lines_ = new LinesPanel(workbench_->session(), this);
  QDockWidget* linesDock = dock(tr("Lines"), "linesDock", lines_, Qt::RightDockWidgetArea);
  linesDock->setMinimumWidth(360);
  inspector_ = new InspectorPanel(workbench_.get(), this);
  // Scrolled: the tools are many, and the window must fit a laptop's screen.
  auto* inspectorScroll = new QScrollArea(this);
  inspectorScroll->setWidget(inspector_);
  inspectorScroll->setWidgetResizable(true);
  inspectorScroll->setFrameShape(QFrame::NoFrame);
  inspectorScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  QDockWidget* inspectorDock = dock(tr("Inspector"), "inspectorDock", inspectorScroll, Qt::RightDockWidgetArea);
  splitDockWidget(linesDock, inspectorDock, Qt::Vertical);
  log_ = new LogPanel(this);
  QDockWidget* logDock = dock(tr("Log"), "logDock", log_, Qt::BottomDockWidgetArea);
  pass_through_ = new PassThroughPanel(this);
  QDockWidget* boxDock = dock(tr("Pass-through"), "passThroughDock", pass_through_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(findChild<QDockWidget*>("parametersDock"), boxDock);
  boxDock->hide();
  colour_panel_ = new ColourPanel(this);
  auto* colourScroll = new QScrollArea(this);
  colourScroll->setWidget(colour_panel_);
  colourScroll->setWidgetResizable(true);
  colourScroll->setFrameShape(QFrame::NoFrame);
  colourScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  QDockWidget* colourDock = dock(tr("Colour seam"), "colourDock", colourScroll, Qt::LeftDockWidgetArea);
  colourDock->setMinimumWidth(360);
  tabifyDockWidget(findChild<QDockWidget*>("parametersDock"), colourDock);
  colourDock->hide();
  findChild<QDockWidget*>("parametersDock")->raise();
  auto* history = new QUndoView(workbench_->session()->undoStack(), this);
  history->setEmptyLabel(tr("<opened>"));
  QDockWidget* historyDock = dock(tr("History"), "historyDock", history, Qt::BottomDockWidgetArea);
  tabifyDockWidget(logDock, historyDock);
  logDock->raise();
  resizeDocks({logDock}, {130}, Qt::Vertical);
  resizeDocks({findChild<QDockWidget*>("parametersDock"), findChild<QDockWidget*>("linesDock")}, {350, 400},
              Qt::Horizontal);
  resizeDocks({findChild<QDockWidget*>("linesDock"), findChild<QDockWidget*>("inspectorDock")}, {330, 420},
              Qt::Vertical);
}

void MainWindow::connectActions() {
  Session* session = workbench_->session();
  QAction* undo = session->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session->undoStack()->createRedoAction(this, tr("&Redo"));
  // The platform's Redo keys, and Ctrl+Shift+Z where the platform has other ones:
  // the same sequence twice makes the shortcut ambiguous, and then no key works.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  if (!redoKeys.contains(QKeySequence("Ctrl+Shift+Z"))) redoKeys.prepend(QKeySequence("Ctrl+Shift+Z"));
  redo->setShortcuts(redoKeys);
  undo->setObjectName("actionUndo");
  redo->setObjectName("actionRedo");
  ui_->menuEdit->addAction(undo);
  ui_->menuEdit->addAction(redo);
  ui_->menuEdit->addSeparator();
  QAction* remove = ui_->menuEdit->addAction(tr("&Delete lines"));
  remove->setObjectName("actionDeleteLines");
  remove->setShortcut(QKeySequence::Delete);
  remove->setToolTip(tr("Delete the selected lines (undoable)"));
  connect(remove, &QAction::triggered, this, [this] {
    const auto uids = workbench_->session()->selection();
    if (uids.empty()) return;
    workbench_->applyEdit([&](const edit::LineSet& s) { return edit::remove(s, uids); });
  });
  ui_->menuEdit->addActions(inspector_->toolActions());
  ui_->menuEdit->addSeparator();
  QAction* add = ui_->menuEdit->addAction(tr("&Add line (two points)"));
  add->setObjectName("actionAddLine");
  add->setShortcut(QKeySequence("Ctrl+Shift+A"));
  connect(add, &QAction::triggered, this, [this] { view_->startAddLine(); });
  QAction* all = ui_->menuEdit->addAction(tr("Select &all lines"));
  all->setShortcut(QKeySequence::SelectAll);
  connect(all, &QAction::triggered, this, [this] {
    std::vector<int> uids;
    for (const auto& l : workbench_->session()->lines().lines()) uids.push_back(l.uid);
    workbench_->session()->setSelection(uids);
  });

  connect(ui_->actionOpenCloud, &QAction::triggered, this, [this] {
    if (!maybeSave()) return;
    const QString folder = QSettings().value("open/lastFolder").toString();
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Open clouds"), folder, kCloudFilter);
    if (files.isEmpty()) return;
    QSettings().setValue("open/lastFolder", QFileInfo(files.front()).absolutePath());
    workbench_->openClouds(files);
  });
  connect(ui_->actionOpenSession, &QAction::triggered, this, [this] {
    if (!maybeSave()) return;
    const QString file = QFileDialog::getOpenFileName(this, tr("Open session"), QSettings().value("open/lastFolder").toString(),
                                                      kSessionFilter);
    if (!file.isEmpty()) workbench_->openSession(file);
  });
  connect(ui_->actionSaveSession, &QAction::triggered, this, [this] {
    Session* s = workbench_->session();
    if (s->filePath().isEmpty()) {
      saveSessionAs();
    } else {
      s->setCamera(view_->cameraState());
      workbench_->saveSession(s->filePath());
    }
  });
  connect(ui_->actionSaveSessionAs, &QAction::triggered, this, &MainWindow::saveSessionAs);
  connect(ui_->actionExportLines, &QAction::triggered, this, [this] {
    auto* dialog = new ExportDialog(*workbench_->session(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { workbench_->exportLines(dialog->request()); });
    dialog->open();
  });
  // File > Capture...: one non-modal dialog, kept while the window lives. A
  // grabbed cloud opens through Workbench::openClouds behind the unsaved guard.
  auto* capture = new QAction(QIcon(":/icons/capture.svg"), tr("Ca&pture..."), this);
  capture->setObjectName("actionCapture");
  capture->setShortcut(QKeySequence("Ctrl+G"));
  capture->setToolTip(tr("Capture a cloud from a sensor, the simulator or a recording (live preview, grab, record)"));
  ui_->menuFile->insertAction(ui_->menuRecent->menuAction(), capture);
  ui_->toolbar->insertAction(ui_->actionSaveSession, capture);
  connect(capture, &QAction::triggered, this, [this] {
    auto* dialog = findChild<CaptureDialog*>();
    if (!dialog) {
      dialog = new CaptureDialog(workbench_.get(), [this] { return maybeSave(); }, this);
      connect(dialog, &CaptureDialog::logMessage, log_, &LogPanel::append);
    }
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
  });
  connect(ui_->actionLoadCalibration, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Load calibration"), QString(),
                                                      tr("Calibration (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty()) workbench_->loadCalibration(file);
  });
  connect(ui_->actionClearCalibration, &QAction::triggered, workbench_.get(), &Workbench::clearCalibration);
  connect(ui_->actionQuit, &QAction::triggered, this, &QWidget::close);
  connect(ui_->actionDetect, &QAction::triggered, workbench_.get(), &Workbench::detect);
  connect(ui_->actionCancel, &QAction::triggered, workbench_.get(), &Workbench::cancel);

  connect(ui_->actionViewSensor, &QAction::triggered, this, [this] { view_->applyPreset(ViewPreset::Sensor); });
  connect(ui_->actionViewTop, &QAction::triggered, this, [this] { view_->applyPreset(ViewPreset::Top); });
  connect(ui_->actionViewFront, &QAction::triggered, this, [this] { view_->applyPreset(ViewPreset::Front); });
  connect(ui_->actionViewSide, &QAction::triggered, this, [this] { view_->applyPreset(ViewPreset::Side); });
  connect(ui_->actionLookAlong, &QAction::triggered, this, [this] {
    if (!view_->lookAlongSelection()) status_->setText(tr("Select a line first (click it in the view or the table)"));
  });

  auto* colours = new QActionGroup(this);
  for (QAction* a : {ui_->actionColorRgb, ui_->actionColorHeight, ui_->actionColorPlane}) colours->addAction(a);
  auto setColour = [this](ColorMode mode) {
    view_->setColorMode(mode);
    const ColorMode shown = view_->colorMode();
    ui_->actionColorRgb->setChecked(shown == ColorMode::Rgb);
    ui_->actionColorHeight->setChecked(shown == ColorMode::Height);
    ui_->actionColorPlane->setChecked(shown == ColorMode::Plane);
    QSignalBlocker block(colour_);
    colour_->setCurrentIndex(static_cast<int>(shown));
  };
  connect(ui_->actionColorRgb, &QAction::triggered, this, [setColour] { setColour(ColorMode::Rgb); });
  connect(ui_->actionColorHeight, &QAction::triggered, this, [setColour] { setColour(ColorMode::Height); });
  connect(ui_->actionColorPlane, &QAction::triggered, this, [setColour] { setColour(ColorMode::Plane); });
  connect(colour_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [setColour](int i) { setColour(static_cast<ColorMode>(i)); });
  ui_->actionColorRgb->setChecked(true);

  auto* sizes = new QActionGroup(this);
  for (int px : {1, 2, 3, 4}) {
    QAction* a = ui_->menuPointSize->addAction(tr("%1 px").arg(px));
    a->setCheckable(true);
    a->setChecked(px == 2);
    sizes->addAction(a);
    connect(a, &QAction::triggered, this, [this, px] { view_->setPointSize(px); });
  }
  // How many points the view draws at most (an even subset of a bigger cloud):
  // the memory and the time of a frame follow this, not the cloud's size.
  auto* drawnMenu = new QMenu(tr("Points &drawn at most"), this);
  drawnMenu->setObjectName("menuDrawnPoints");
  const QList<QAction*> viewActions = ui_->menuView->actions();
  const int afterSize = viewActions.indexOf(ui_->menuPointSize->menuAction()) + 1;
  ui_->menuView->insertMenu(afterSize < viewActions.size() ? viewActions[afterSize] : nullptr, drawnMenu);
  auto* budgets = new QActionGroup(this);
  const qulonglong budget =
      QSettings().value("view/maxDrawnPoints", qulonglong(CloudActor::kDefaultDrawBudget)).toULongLong();
  view_->setDrawBudget(static_cast<std::size_t>(budget));
  for (const qulonglong millions : {1ULL, 3ULL, 10ULL, 30ULL}) {
    QAction* a = drawnMenu->addAction(tr("%1 million").arg(millions));
    a->setCheckable(true);
    a->setChecked(millions * 1000000 == view_->drawBudget());
    budgets->addAction(a);
    connect(a, &QAction::triggered, this, [this, millions] {
      QSettings().setValue("view/maxDrawnPoints", millions * 1000000);
      view_->setDrawBudget(static_cast<std::size_t>(millions * 1000000));
    });
  }
  const std::pair<QAction*, Layer> layers[] = {{ui_->actionShowCloud, Layer::Cloud},
                                               {ui_->actionShowPlanes, Layer::Planes},
                                               {ui_->actionShowLines, Layer::Lines},
                                               {ui_->actionShowCorners, Layer::Corners},
                                               {ui_->actionShowAxes, Layer::Axes},
                                               {ui_->actionShowScale, Layer::Scale}};
  for (const auto& [action, layer] : layers) {
    action->setChecked(layer != Layer::Planes);
    const Layer l = layer;
    connect(action, &QAction::toggled, this, [this, l](bool on) { view_->setLayerVisible(l, on); });
  }
  connect(ui_->actionUserGuide, &QAction::triggered, this, [this] {
    auto* guide = findChild<UserGuideDialog*>();
    if (!guide) guide = new UserGuideDialog(this);
    guide->show();
    guide->raise();
  });
  connect(ui_->actionKeyboard, &QAction::triggered, this, [this] {
    auto* keys = new KeyboardDialog(this, this);
    keys->setAttribute(Qt::WA_DeleteOnClose);
    keys->show();
  });
  connect(ui_->actionAbout, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About Seamline"),
                       tr("<b>Seamline %1</b><p>Finds weld seams in 3D captures of a workpiece and exports them for the "
                          "robot's path planner.</p><p>Mouse: left drag rotates, middle drag (or Shift+left) pans, "
                          "wheel or right drag zooms; a click selects a line or shows a point.</p>")
                           .arg(QCoreApplication::applicationVersion()));
  });
}

void MainWindow::connectWorkbench() {
  Workbench* w = workbench_.get();
  Session* s = w->session();
  connect(w, &Workbench::logMessage, log_, &LogPanel::append);
  connect(w, &Workbench::error, this, &MainWindow::showError);
  connect(w, &Workbench::status, status_, &QLabel::setText);
  connect(w, &Workbench::recentFileUsed, this, &MainWindow::addRecentFile);
  connect(w, &Workbench::displayedConfigChanged, this, [this] { parameters_->setConfig(workbench_->displayedConfig()); });
  connect(w, &Workbench::configRejected, this, [this] {
    status_->setText(tr("The change was not applied: see the log. The previous result stays."));
  });
  connect(parameters_, &ParametersPanel::configEdited, w, &Workbench::requestConfig);
  connect(parameters_, &ParametersPanel::resetRequested, w, &Workbench::resetConfig);
  connect(parameters_, &ParametersPanel::loadRequested, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Load configuration"), QString(),
                                                      tr("Configuration (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty()) workbench_->loadConfigFile(file);
  });
  connect(parameters_, &ParametersPanel::saveRequested, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Save configuration"), "seamline.yaml",
                                                      tr("Configuration (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty()) workbench_->saveConfigFile(file);
  });
  connect(lines_, &LinesPanel::keepRequested, w, &Workbench::setKept);
  connect(lines_, &LinesPanel::lookAlongRequested, ui_->actionLookAlong, &QAction::trigger);
  connect(view_, &SceneView::statusMessage, status_, &QLabel::setText);
  connect(view_, &SceneView::pointPicked, inspector_, &InspectorPanel::setPickedPoint);
  connect(view_, &SceneView::editFinished, this, [this](const edit::LineEdit& e) {
    workbench_->applyEdit([&](const edit::LineSet&) { return e; });
  });
  connect(view_, &SceneView::lineDrawn, this, [this](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {
    workbench_->applyEdit([&](const edit::LineSet& s) { return edit::addLine(s, p0, p1); });
  });
  connect(inspector_, &InspectorPanel::addLineRequested, view_, &SceneView::startAddLine);

  JobRunner* jobs = w->jobs();
  connect(jobs, &JobRunner::started, this, [this](const QString& title) {
    progress_->setValue(0);
    progress_->setFormat(title + " %p%");
    progress_->show();
    cancel_->show();
    status_->setText(title + "...");
    updateActions();
  });
  connect(jobs, &JobRunner::progressChanged, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(f * 1000));
    progress_->setToolTip(stage);
  });
  connect(jobs, &JobRunner::finished, this, [this](const QString& title, const JobOutcome& outcome) {
    progress_->hide();
    cancel_->hide();
    switch (outcome.status) {
      case JobOutcome::Status::Done: status_->setText(tr("%1: done in %2 ms").arg(title).arg(outcome.ms, 0, 'f', 0)); break;
      case JobOutcome::Status::Cancelled: status_->setText(tr("%1: cancelled").arg(title)); break;
      case JobOutcome::Status::Failed: status_->setText(tr("%1: failed (see the log)").arg(title)); break;
    }
    updateActions();
  });
  connect(s, &Session::modifiedChanged, this, &MainWindow::updateTitle);
  connect(s, &Session::filePathChanged, this, &MainWindow::updateTitle);
  connect(s, &Session::cloudChanged, this, [this] {
    updateActions();
    const bool colour = view_->cloudHasColor();
    ui_->actionColorRgb->setEnabled(colour);
    ui_->actionColorRgb->setChecked(view_->colorMode() == ColorMode::Rgb);
    ui_->actionColorHeight->setChecked(view_->colorMode() == ColorMode::Height);
    QSignalBlocker block(colour_);
    colour_->setCurrentIndex(static_cast<int>(view_->colorMode()));
    const QString drawn = view_->drawnPointsNote();
    // Queued: after the workbench's "Loaded ..." line, which follows this signal.
    if (!drawn.isEmpty()) QTimer::singleShot(0, log_, [this, drawn] { log_->append(LogLevel::Info, drawn); });
    if (workbench_->session()->hasCloud() && workbench_->session()->lines().empty())
      status_->setText(tr("Loaded. Detect seams (Ctrl+D) to find the lines.") + (drawn.isEmpty() ? "" : " " + drawn));
  });
  connect(s, &Session::linesChanged, this, &MainWindow::updateActions);
  connect(s, &Session::selectionChanged, this, &MainWindow::updateActions);
  connect(s, &Session::calibrationChanged, this, &MainWindow::updateActions);
  connect(s, &Session::pathsChanged, this, &MainWindow::updateActions);
}

void MainWindow::connectPassThrough() {
  QDockWidget* boxDock = findChild<QDockWidget*>("passThroughDock");
  QAction* toggle = ui_->menuEdit->addAction(tr("&Pass-through box"));
  toggle->setObjectName("actionPassThroughBox");
  toggle->setCheckable(true);
  toggle->setShortcut(QKeySequence("Ctrl+B"));
  toggle->setToolTip(tr("Set the pass-through limits with a box in the view"));
  auto preview = [this] {
    std::size_t kept = 0;
    const std::vector<std::uint8_t> inside = workbench_->previewPassThrough(pass_through_->params(), &kept);
    view_->setInsideMask(&inside);
    pass_through_->setKept(kept, workbench_->session()->hasCloud() ? workbench_->session()->cloud()->size() : 0);
  };
  // The box of the current parameters, with the cloud's extent where a limit is open.
  auto fromParameters = [this, preview] {
    const PassThroughParams& p = workbench_->displayedConfig().edges.passthrough;
    const Eigen::AlignedBox3d cloud = view_->cloudBounds();
    auto pick = [](double limit, double fallback) { return std::isfinite(limit) ? limit : fallback; };
    Eigen::AlignedBox3d b(Eigen::Vector3d(pick(p.x.min, cloud.min().x()), pick(p.y.min, cloud.min().y()), pick(p.z.min, cloud.min().z())),
                          Eigen::Vector3d(pick(p.x.max, cloud.max().x()), pick(p.y.max, cloud.max().y()), pick(p.z.max, cloud.max().z())));
    view_->setPassThroughBox(b);
    pass_through_->setBox(view_->passThroughBox());
    pass_through_->setMaxRange(p.max_range);
    preview();
  };
  connect(toggle, &QAction::toggled, this, [this, toggle, boxDock, fromParameters](bool on) {
    if (on && !workbench_->session()->hasCloud()) {
      status_->setText(tr("Open a cloud first"));
      QSignalBlocker block(toggle);
      toggle->setChecked(false);
      return;
    }
    boxDock->setVisible(on);
    if (on) {
      boxDock->raise();
      fromParameters();
    }
    view_->setPassThroughBoxVisible(on);
  });
  connect(boxDock, &QDockWidget::visibilityChanged, this, [this, toggle, boxDock](bool) {
    if (!boxDock->isVisible() && toggle->isChecked()) toggle->setChecked(false);
  });
  connect(view_, &SceneView::passThroughBoxChanged, this, [this, preview](const Eigen::AlignedBox3d& b) {
    pass_through_->setBox(b);
    preview();
  });
  connect(pass_through_, &PassThroughPanel::boxEdited, this, [this, preview](const Eigen::AlignedBox3d& b) {
    view_->setPassThroughBox(b);
    preview();
  });
  connect(pass_through_, &PassThroughPanel::maxRangeEdited, this, preview);
  connect(pass_through_, &PassThroughPanel::fromParametersRequested, this, fromParameters);
  connect(pass_through_, &PassThroughPanel::wholeCloudRequested, this, [this, preview] {
    view_->setPassThroughBox(view_->cloudBounds());
    pass_through_->setBox(view_->passThroughBox());
    preview();
  });
  connect(pass_through_, &PassThroughPanel::applyRequested, this, [this] {
    Config config = workbench_->displayedConfig();
    config.edges.passthrough = pass_through_->params();
    workbench_->applyConfigNow(config);
  });
  connect(workbench_->session(), &Session::cloudChanged, this, [toggle] { toggle->setChecked(false); });
}

bool MainWindow::offerRecovery() {
  const QStringList files = Autosave::orphans();
  if (files.isEmpty()) return false;
  QMessageBox box(QMessageBox::Question, tr("Restore unsaved work?"),
                  tr("Seamline did not close properly. Its unsaved session from %1 can be restored.")
                      .arg(QFileInfo(files.front()).lastModified().toString("yyyy-MM-dd HH:mm:ss")),
                  QMessageBox::Yes | QMessageBox::No, this);
  box.setObjectName("recoveryBox");
  box.setButtonText(QMessageBox::Yes, tr("Restore"));
  box.setButtonText(QMessageBox::No, tr("Discard"));
  if (box.exec() != QMessageBox::Yes) {
    for (const QString& f : files) QFile::remove(f);
    return false;
  }
  const QString recovered = files.front();
  auto once = std::make_shared<QMetaObject::Connection>();
  *once = connect(workbench_.get(), &Workbench::cloudsOpened, this, [this, recovered, once](bool ok) {
    disconnect(*once);
    if (!ok) return;
    QFile::remove(recovered);  // this process autosaves it again, under its own name
    status_->setText(tr("Restored the unsaved session: save it to keep it"));
  });
  workbench_->openSession(recovered, true);
  return true;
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

void MainWindow::updateTitle() {
  setWindowTitle(workbench_->session()->displayName() + " - Seamline");
}

void MainWindow::updateActions() {
  const Session* s = workbench_->session();
  const bool busy = workbench_->jobs()->busy();
  ui_->actionDetect->setEnabled(s->hasCloud());
  ui_->actionCancel->setEnabled(busy);
  ui_->actionExportLines->setEnabled(!s->lines().empty());
  ui_->actionSaveSession->setEnabled(s->hasCloud());
  ui_->actionSaveSessionAs->setEnabled(s->hasCloud());
  ui_->actionLookAlong->setEnabled(!s->selection().empty());
  ui_->actionClearCalibration->setEnabled(s->calibration().has_value());
  ui_->actionExtractSeam->setEnabled(s->hasCloud() && s->cloud()->hasColor());
  ui_->actionExportPath->setEnabled(!s->paths().empty());
}

bool MainWindow::saveSessionAs() {
  Session* s = workbench_->session();
  QString start = s->filePath();
  if (start.isEmpty() && !s->sources().empty())
    start = QFileInfo(s->sources().front().path).absolutePath() + "/" +
            QFileInfo(s->sources().front().path).completeBaseName() + ".seamline";
  QString file = QFileDialog::getSaveFileName(this, tr("Save session"), start, kSessionFilter);
  if (file.isEmpty()) return false;
  if (!file.endsWith(".seamline")) file += ".seamline";
  s->setCamera(view_->cameraState());
  return workbench_->saveSession(file);
}

bool MainWindow::maybeSave() {
  Session* s = workbench_->session();
  if (!s->isModified() || !s->hasCloud()) return true;
  QMessageBox box(QMessageBox::Question, tr("Unsaved changes"),
                  tr("The session %1 has unsaved changes. Save them?").arg(s->displayName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("unsavedBox");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      if (!s->filePath().isEmpty()) {
        s->setCamera(view_->cameraState());
        return workbench_->saveSession(s->filePath());
      }
      return saveSessionAs();
    case QMessageBox::Discard: return true;
    default: return false;
  }
}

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
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  saveWorkspace();
  workbench_->cancel();
  workbench_->jobs()->wait();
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
  if (!maybeSave()) return;
  openPaths(paths);
}

void MainWindow::openPaths(const QStringList& paths) {
  if (paths.size() == 1 && paths.front().endsWith(".seamline"))
    workbench_->openSession(paths.front());
  else
    workbench_->openClouds(paths);
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList files = settings.value(kRecent).toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecent) files.removeLast();
  settings.setValue(kRecent, files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  ui_->menuRecent->clear();
  const QStringList files = QSettings().value(kRecent).toStringList();
  for (const QString& f : files) {
    QAction* a = ui_->menuRecent->addAction(QFileInfo(f).fileName());
    a->setToolTip(f);
    a->setStatusTip(f);
    connect(a, &QAction::triggered, this, [this, f] {
      if (maybeSave()) openPaths({f});
    });
  }
  ui_->menuRecent->setEnabled(!files.isEmpty());
}

}  // namespace seamline::app
