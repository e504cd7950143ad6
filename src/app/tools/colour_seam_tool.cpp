#include "app/tools/colour_seam_tool.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QPushButton>

#include "app/dialogs/path_export_dialog.h"
#include "app/panels/colour_panel.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/errors.h"
#include "seam/color_mask.h"
#include "ui_colour_panel.h"

namespace seamline::app {

ColourSeamTool::ColourSeamTool(const ToolContext& context) : WorkbenchTool(context) {
  panel_ = new ColourPanel(window());
  dock_ = makeDock("colourDock", tr("Colour seam"), panel_, true);
  dock_->setMinimumWidth(360);
  toggle_ = makeAction("actionColourSeam", tr("&Colour seam tool"), "Ctrl+K", ":/icons/colour-seam.svg",
                       tr("Segment a seam drawn with a marker and turn it into a path"));
  toggle_->setCheckable(true);
  extract_ = makeAction("actionExtractSeam", tr("E&xtract colour seam"), {}, {},
                        tr("Extract the colour-marked seam with the colour tool's ranges"));
  export_ = makeAction("actionExportPath", tr("Export &paths..."), {}, {},
                       tr("Write the kept paths (colour seams, curved seams) for the path planner"));
  connect(toggle_, &QAction::toggled, this, [this](bool on) { on ? activate() : deactivate(); });
  connect(extract_, &QAction::triggered, this,
          [this] { workbench()->colourSeam()->extract(panel_->params(), panel_->everyBlob()); });
  connect(export_, &QAction::triggered, this, &ColourSeamTool::exportPath);
  connect(dock_, &QDockWidget::visibilityChanged, this, [this](bool) {
    // Closed with its own button: the mask goes with it.
    if (dock_->isHidden() && toggle_->isChecked()) toggle_->setChecked(false);
  });
  connectPanel();
  connectPicking();
  Session* session = workbench()->session();
  auto showPaths = [this, session] {
    panel_->setPaths(session->paths(), session->calibration().has_value());
    export_->setEnabled(
        std::any_of(session->paths().begin(), session->paths().end(), [](const OrientedPath& p) { return p.kept; }));
  };
  connect(session, &Session::pathsChanged, this, showPaths);
  connect(session, &Session::calibrationChanged, this, showPaths);
  connect(session, &Session::cloudChanged, this, [this, session, showPaths] {
    panel_->setParams(session->config().seam);
    showPaths();
    extract_->setEnabled(session->hasCloud() && session->cloud()->hasColor());
    if (toggle_->isChecked()) preview();
  });
  extract_->setEnabled(false);
  export_->setEnabled(false);
}

QList<ToolAction> ColourSeamTool::actions() {
  return {{toggle_, MenuId::Tools, 10, 31}, {extract_, MenuId::Tools, 11}, {export_, MenuId::File, 31}};
}

QList<ToolDock> ColourSeamTool::docks() { return {{dock_, Qt::LeftDockWidgetArea, "parametersDock", {}, true}}; }

void ColourSeamTool::connectPanel() {
  connect(panel_, &ColourPanel::paramsEdited, this, &ColourSeamTool::preview);
  connect(panel_->ui()->showMask, &QCheckBox::toggled, this, &ColourSeamTool::preview);
  // Live while a handle moves: the view draws its subset until the handle is let go.
  connect(panel_, &ColourPanel::dragStarted, this, [this] { view()->setInteracting(true); });
  connect(panel_, &ColourPanel::dragFinished, this, [this] { view()->setInteracting(false); });
  connect(panel_, &ColourPanel::extractRequested, extract_, &QAction::trigger);
  connect(panel_, &ColourPanel::trimRequested, this, [this](edit::PathEnd end, double metres) {
    workbench()->pathEdits()->trim(panel_->chosenPathIds(), end, metres);
  });
  connect(panel_, &ColourPanel::reverseRequested, this,
          [this] { workbench()->pathEdits()->reverse(panel_->chosenPathIds()); });
  connect(panel_, &ColourPanel::deleteRequested, this,
          [this] { workbench()->pathEdits()->remove(panel_->chosenPathIds()); });
  connect(panel_, &ColourPanel::exportRequested, this, &ColourSeamTool::exportPath);
}

void ColourSeamTool::connectPicking() {
  connect(panel_, &ColourPanel::pickRequested, this, [this](bool on) {
    if (!on) {
      view()->cancelMode();
      return;
    }
    if (!workbench()->session()->hasCloud() || !workbench()->session()->cloud()->hasColor()) {
      panel_->setPicking(false);
      emit workbench()->notices()->status(tr("Pick colour: the cloud has no colour"));
      return;
    }
    view()->startPick(PickPurpose::Colour, tr("Pick colour: click the marker in the view or in the image"));
  });
  connect(view(), &SceneView::toolPointPicked, this,
          [this](PickPurpose purpose, qint64 index, const Eigen::Vector3d&, const QPoint&) {
            if (purpose == PickPurpose::Colour) pickAt(index);
          });
  connect(view(), &SceneView::statusMessage, this, [this](const QString&) {
    // A cancelled pick (Esc) unchecks the button.
    if (view()->pickPurpose() != PickPurpose::Colour) panel_->setPicking(false);
  });
  connect(panel_, &ColourPanel::imagePicked, this, [this](int x, int y) {
    const auto cloud = workbench()->session()->cloud();
    if (!cloud || !cloud->isOrganized()) return;
    if (view()->pickPurpose() == PickPurpose::Colour) view()->cancelMode();
    pickAt(static_cast<qint64>(y) * cloud->width + x);
  });
}

void ColourSeamTool::activate() {
  QSignalBlocker block(toggle_);
  if (!workbench()->session()->hasCloud()) {
    emit workbench()->notices()->status(tr("Open a cloud with colour first"));
    toggle_->setChecked(false);
    return;
  }
  toggle_->setChecked(true);
  dock_->show();
  dock_->raise();
  panel_->setParams(workbench()->detection()->displayedConfig().seam);
  preview();
}

void ColourSeamTool::deactivate() {
  QSignalBlocker block(toggle_);
  toggle_->setChecked(false);
  dock_->hide();
  if (view()->pickPurpose() == PickPurpose::Colour) view()->cancelMode();
  mask_.clear();
  view()->setMarkMask(nullptr, Rgb{});
}

void ColourSeamTool::preview() {
  if (!toggle_->isChecked()) return;
  QElapsedTimer clock;
  clock.start();
  const auto cloud = workbench()->session()->cloud();
  std::size_t marked = 0;
  mask_ = workbench()->colourSeam()->previewMask(panel_->params(), &marked);
  const Rgb colour = panel_->maskColour();
  const bool show = panel_->ui()->showMask->isChecked() && !mask_.empty();
  view()->setMarkMask(show ? &mask_ : nullptr, colour);
  if (cloud && !cloud->hasColor()) {
    panel_->ui()->markedCount->setText(tr("the cloud has no colour"));
  } else {
    panel_->setMarked(marked, cloud ? cloud->size() : 0);
  }
  panel_->setImage(cloud ? maskImage(*cloud, show ? mask_ : std::vector<std::uint8_t>{}, colour) : QImage());
  last_preview_ms_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

void ColourSeamTool::pickAt(qint64 index) {
  const auto cloud = workbench()->session()->cloud();
  panel_->setPicking(false);
  if (!cloud || index < 0 || static_cast<std::size_t>(index) >= cloud->size()) return;
  Rgb c;
  try {
    c = seam::colourAround(*cloud, static_cast<std::size_t>(index));
  } catch (const Error& e) {
    emit workbench()->notices()->status(QString::fromStdString(e.what()));
    return;
  }
  const SeamParams p = seam::rangesAround(c, panel_->params());
  panel_->setParams(p);
  int h, s, v;
  seam::rgbToHsv(c, h, s, v);
  workbench()->notices()->info(tr("Picked colour RGB %1 %2 %3 (HSV %4 %5 %6): ranges %7")
                                   .arg(c.r)
                                   .arg(c.g)
                                   .arg(c.b)
                                   .arg(h)
                                   .arg(s)
                                   .arg(v)
                                   .arg(p.color_space == ColorSpace::Hsv ? tr("H %1-%2, S %3-%4, V %5-%6")
                                                                               .arg(p.hue.min)
                                                                               .arg(p.hue.max)
                                                                               .arg(p.sat.min)
                                                                               .arg(p.sat.max)
                                                                               .arg(p.val.min)
                                                                               .arg(p.val.max)
                                                                         : tr("R %1-%2, G %3-%4, B %5-%6")
                                                                               .arg(p.red.min)
                                                                               .arg(p.red.max)
                                                                               .arg(p.green.min)
                                                                               .arg(p.green.max)
                                                                               .arg(p.blue.min)
                                                                               .arg(p.blue.max)));
  preview();
}

void ColourSeamTool::exportPath() {
  if (workbench()->session()->paths().empty()) {
    emit workbench()->notices()->error(
        tr("Nothing to export"),
        tr("There is no path: extract a colour seam, or detect the seams of a pipe on a plate."));
    return;
  }
  auto* dialog = new PathExportDialog(*workbench()->session(), window());
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this,
          [this, dialog] { workbench()->pathEdits()->exportPaths(dialog->path(), dialog->robotFrame()); });
  dialog->open();
}

}  // namespace seamline::app
