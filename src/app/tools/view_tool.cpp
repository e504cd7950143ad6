#include "app/tools/view_tool.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QSettings>
#include <QTimer>
#include <QWidgetAction>

#include "app/view/scene_view.h"
#include "app/workbench.h"

namespace seamline::app {

ViewTool::ViewTool(const ToolContext& context) : WorkbenchTool(context) {
  createPresets();
  createColouring();
  createSizes();
  createLayers();
  Session* s = workbench()->session();
  connect(s, &Session::cloudChanged, this, &ViewTool::cloudChanged);
  connect(s, &Session::selectionChanged, this, [this, s] { look_->setEnabled(!s->selection().empty()); });
  look_->setEnabled(false);
}

QList<ToolAction> ViewTool::actions() { return actions_; }

void ViewTool::createPresets() {
  struct Preset {
    const char* name;
    QString text, keys, icon, tip;
    ViewPreset preset;
  };
  const Preset presets[] = {{"actionViewSensor", tr("&Sensor view"), "Ctrl+1", ":/icons/view-sensor.svg",
                             tr("Reset the view: as the sensor saw the part"), ViewPreset::Sensor},
                            {"actionViewTop", tr("&Top view"), "Ctrl+2", ":/icons/view-top.svg",
                             tr("Look down on the part"), ViewPreset::Top},
                            {"actionViewFront", tr("&Front view"), "Ctrl+3", ":/icons/view-front.svg",
                             tr("Level, from the sensor's side"), ViewPreset::Front},
                            {"actionViewSide", tr("Si&de view"), "Ctrl+4", ":/icons/view-side.svg",
                             tr("Level, a quarter turn around the part"), ViewPreset::Side}};
  int order = 10;
  for (const Preset& p : presets) {
    QAction* a = makeAction(p.name, p.text, p.keys, p.icon, p.tip);
    const ViewPreset preset = p.preset;
    connect(a, &QAction::triggered, this, [this, preset] { view()->applyPreset(preset); });
    actions_ << ToolAction{a, MenuId::View, order, 40 + order - 10};
    ++order;
  }
  look_ = makeAction("actionLookAlong", tr("&Look along the selected line"), "Ctrl+L", ":/icons/look-along.svg",
                     tr("Look along the selected seam"));
  connect(look_, &QAction::triggered, this, [this] {
    if (!view()->lookAlongSelection())
      emit workbench()->notices()->status(tr("Select a line first (click it in the view or the table)"));
  });
  actions_ << ToolAction{look_, MenuId::View, 14, 44};
}

void ViewTool::createColouring() {
  rgb_ = makeAction("actionColorRgb", tr("Colour by &RGB"), {}, {}, tr("The cloud's own colours"));
  height_ = makeAction("actionColorHeight", tr("Colour by &height"), {}, {},
                       tr("Height above the largest plane (the table)"));
  plane_ = makeAction("actionColorPlane", tr("Colour by &plane"), {}, {},
                      tr("Each plane its colour, unassigned points grey"));
  capture_ = makeAction("actionColorCapture", tr("Colour by &capture"), {}, {},
                        tr("Each capture of a cloud its colour (the clouds of several robot poses)"));
  auto* group = new QActionGroup(this);
  int order = 20;
  for (QAction* a : {rgb_, height_, plane_, capture_}) {
    a->setCheckable(true);
    group->addAction(a);
    actions_ << ToolAction{a, MenuId::View, order++};
  }
  connect(rgb_, &QAction::triggered, this, [this] { setColour(ColorMode::Rgb); });
  connect(height_, &QAction::triggered, this, [this] { setColour(ColorMode::Height); });
  connect(plane_, &QAction::triggered, this, [this] { setColour(ColorMode::Plane); });
  connect(capture_, &QAction::triggered, this, [this] { setColour(ColorMode::Capture); });
  rgb_->setChecked(true);
  // The toolbar's box: "Colour [RGB]".
  auto* box = new QWidget(window());
  auto* layout = new QHBoxLayout(box);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->addWidget(new QLabel(tr("Colour"), box));
  colour_ = new QComboBox(box);
  colour_->setObjectName("colourBox");
  colour_->addItems({tr("RGB"), tr("Height"), tr("Plane"), tr("Capture")});
  colour_->setToolTip(tr("Colour the cloud by its RGB, by height above the largest plane, by plane, or by capture"));
  layout->addWidget(colour_);
  connect(colour_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int i) { setColour(static_cast<ColorMode>(i)); });
  auto* boxAction = new QWidgetAction(this);
  boxAction->setDefaultWidget(box);
  actions_ << ToolAction{boxAction, MenuId::View, -1, 50};
}

void ViewTool::setColour(ColorMode mode) {
  view()->setColorMode(mode);
  const ColorMode shown = view()->colorMode();
  showColour(shown);
}

void ViewTool::showColour(ColorMode shown) {
  rgb_->setChecked(shown == ColorMode::Rgb);
  height_->setChecked(shown == ColorMode::Height);
  plane_->setChecked(shown == ColorMode::Plane);
  capture_->setChecked(shown == ColorMode::Capture);
  QSignalBlocker block(colour_);
  colour_->setCurrentIndex(static_cast<int>(shown));
}

void ViewTool::createSizes() {
  auto* sizeMenu = new QMenu(tr("&Point size"), window());
  sizeMenu->setObjectName("menuPointSize");
  auto* sizes = new QActionGroup(this);
  // 0: automatic, from the cloud's spacing and the zoom (a sparse scan is not dust).
  for (int px : {0, 1, 2, 3, 4, 6}) {
    QAction* a = sizeMenu->addAction(px == 0 ? tr("&Automatic (from the point spacing)") : tr("%1 px").arg(px));
    a->setObjectName(QString("actionPointSize%1").arg(px));
    a->setCheckable(true);
    a->setChecked(px == 0);
    sizes->addAction(a);
    connect(a, &QAction::triggered, this, [this, px] { view()->setPointSize(px); });
  }
  actions_ << ToolAction{sizeMenu->menuAction(), MenuId::View, 23};
  // How many points the view draws at most (an even subset of a bigger cloud):
  // the memory and the time of a frame follow this, not the cloud's size.
  auto* drawnMenu = new QMenu(tr("Points &drawn at most"), window());
  drawnMenu->setObjectName("menuDrawnPoints");
  auto* budgets = new QActionGroup(this);
  const qulonglong budget =
      QSettings().value("view/maxDrawnPoints", qulonglong(CloudActor::kDefaultDrawBudget)).toULongLong();
  view()->setDrawBudget(static_cast<std::size_t>(budget));
  for (const qulonglong thousands : {1000ULL, 1500ULL, 3000ULL, 10000ULL, 30000ULL}) {
    const qulonglong points = thousands * 1000;
    QAction* a = drawnMenu->addAction(tr("%1 million").arg(double(thousands) / 1000));
    a->setCheckable(true);
    a->setChecked(points == view()->drawBudget());
    budgets->addAction(a);
    connect(a, &QAction::triggered, this, [this, points] {
      QSettings().setValue("view/maxDrawnPoints", points);
      view()->setDrawBudget(static_cast<std::size_t>(points));
    });
  }
  actions_ << ToolAction{drawnMenu->menuAction(), MenuId::View, 24};
}

void ViewTool::createLayers() {
  const std::tuple<const char*, QString, QString, Layer> layers[] = {
      {"actionShowCloud", tr("Show &cloud"), QString(), Layer::Cloud},
      {"actionShowPlanes", tr("Show &planes"), tr("Each plane of the detection as a translucent patch in its colour"),
       Layer::Planes},
      {"actionShowLines", tr("Show &lines"), QString(), Layer::Lines},
      {"actionShowCorners", tr("Show c&orners"), QString(), Layer::Corners},
      {"actionShowAxes", tr("Show sensor and robot &axes"), QString(), Layer::Axes},
      {"actionShowScale", tr("Show &scale bar"), QString(), Layer::Scale}};
  int order = 30;
  for (const auto& [name, text, tip, layer] : layers) {
    QAction* a = makeAction(name, text, {}, {}, tip);
    a->setCheckable(true);
    a->setChecked(layer != Layer::Planes);
    const Layer l = layer;
    connect(a, &QAction::toggled, this, [this, l](bool on) { view()->setLayerVisible(l, on); });
    actions_ << ToolAction{a, MenuId::View, order++};
  }
}

void ViewTool::cloudChanged() {
  rgb_->setEnabled(view()->cloudHasColor());
  showColour(view()->colorMode());
  const QString drawn = view()->drawnPointsNote();
  Notices* notices = workbench()->notices();
  // Queued: after the "Loaded ..." line, which follows the session's signal.
  if (!drawn.isEmpty()) QTimer::singleShot(0, notices, [notices, drawn] { notices->info(drawn); });
  Session* s = workbench()->session();
  if (s->hasCloud() && s->lines().empty())
    emit notices->status(tr("Loaded. Detect seams (Ctrl+D) to find the lines.") + (drawn.isEmpty() ? "" : " " + drawn));
}

}  // namespace seamline::app
