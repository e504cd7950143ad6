#include "app/colour_tool.h"

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QPushButton>
#include <QCheckBox>

#include "app/dialogs/path_export_dialog.h"
#include "app/panels/colour_panel.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/errors.h"
#include "seam/color_mask.h"
#include "ui_colour_panel.h"

namespace seamline::app {

ColourTool::ColourTool(Workbench* workbench, SceneView* view, ColourPanel* panel, QDockWidget* dock, QAction* toggle,
                       QWidget* dialog_parent)
    : QObject(panel), workbench_(workbench), view_(view), panel_(panel), dock_(dock), toggle_(toggle),
      parent_(dialog_parent) {
  Session* session = workbench_->session();
  connect(toggle_, &QAction::toggled, this, &ColourTool::setOn);
  connect(dock_, &QDockWidget::visibilityChanged, this, [this](bool) {
    // Closed with its own button: the mask goes with it.
    if (dock_->isHidden() && toggle_->isChecked()) toggle_->setChecked(false);
  });
  connect(panel_, &ColourPanel::paramsEdited, this, &ColourTool::preview);
  connect(panel_->ui()->showMask, &QCheckBox::toggled, this, &ColourTool::preview);
  // Live while a handle moves: the view draws its subset until the handle is let go.
  connect(panel_, &ColourPanel::dragStarted, this, [this] { view_->setInteracting(true); });
  connect(panel_, &ColourPanel::dragFinished, this, [this] { view_->setInteracting(false); });
  connect(panel_, &ColourPanel::pickRequested, this, [this](bool on) {
    if (!on) {
      view_->cancelMode();
      return;
    }
    if (!workbench_->session()->hasCloud() || !workbench_->session()->cloud()->hasColor()) {
      panel_->setPicking(false);
      emit workbench_->status(tr("Pick colour: the cloud has no colour"));
      return;
    }
    view_->startPick(PickPurpose::Colour, tr("Pick colour: click the marker in the view or in the image"));
  });
  connect(view_, &SceneView::toolPointPicked, this, [this](PickPurpose purpose, qint64 index, const Eigen::Vector3d&, const QPoint&) {
    if (purpose == PickPurpose::Colour) pickAt(index);
  });
  connect(view_, &SceneView::statusMessage, this, [this](const QString&) {
    // A cancelled pick (Esc) unchecks the button.
    if (view_->pickPurpose() != PickPurpose::Colour) panel_->setPicking(false);
  });
  connect(panel_, &ColourPanel::imagePicked, this, [this](int x, int y) {
    const auto cloud = workbench_->session()->cloud();
    if (!cloud || !cloud->isOrganized()) return;
    if (view_->pickPurpose() == PickPurpose::Colour) view_->cancelMode();
    pickAt(static_cast<qint64>(y) * cloud->width + x);
  });
  connect(panel_, &ColourPanel::extractRequested, this, [this] { workbench_->extractSeam(panel_->params()); });
  connect(panel_, &ColourPanel::trimRequested, this,
          [this](edit::PathEnd end, double metres) { trim(end == edit::PathEnd::Start ? 0 : 1, metres); });
  connect(panel_, &ColourPanel::reverseRequested, this, [this] {
    workbench_->applyPathEdit(
        [](const std::vector<OrientedPath>& paths) {
          std::vector<OrientedPath> out;
          for (const auto& p : paths) out.push_back(edit::reversePath(p));
          return out;
        },
        tr("Reverse the path"));
  });
  connect(panel_, &ColourPanel::deleteRequested, this, [this] {
    workbench_->applyPathEdit([](const std::vector<OrientedPath>&) { return std::vector<OrientedPath>{}; },
                              tr("Delete the path"));
  });
  connect(panel_, &ColourPanel::exportRequested, this, &ColourTool::exportPath);
  auto showPaths = [this] {
    panel_->setPaths(workbench_->session()->paths(), workbench_->session()->calibration().has_value());
  };
  connect(session, &Session::pathsChanged, this, showPaths);
  connect(session, &Session::calibrationChanged, this, showPaths);
  connect(session, &Session::cloudChanged, this, [this, showPaths] {
    panel_->setParams(workbench_->session()->config().seam);
    showPaths();
    if (toggle_->isChecked()) preview();
  });
}

void ColourTool::setOn(bool on) {
  if (on && !workbench_->session()->hasCloud()) {
    emit workbench_->status(tr("Open a cloud with colour first"));
    QSignalBlocker block(toggle_);
    toggle_->setChecked(false);
    return;
  }
  dock_->setVisible(on);
  if (on) {
    dock_->raise();
    panel_->setParams(workbench_->displayedConfig().seam);
    preview();
  } else {
    if (view_->pickPurpose() == PickPurpose::Colour) view_->cancelMode();
    mask_.clear();
    view_->setMarkMask(nullptr, Rgb{});
  }
}

void ColourTool::preview() {
  if (!toggle_->isChecked()) return;
  QElapsedTimer clock;
  clock.start();
  const auto cloud = workbench_->session()->cloud();
  std::size_t marked = 0;
  mask_ = workbench_->previewColourMask(panel_->params(), &marked);
  const Rgb colour = panel_->maskColour();
  const bool show = panel_->ui()->showMask->isChecked() && !mask_.empty();
  view_->setMarkMask(show ? &mask_ : nullptr, colour);
  if (cloud && !cloud->hasColor()) {
    panel_->ui()->markedCount->setText(tr("the cloud has no colour"));
  } else {
    panel_->setMarked(marked, cloud ? cloud->size() : 0);
  }
  panel_->setImage(cloud ? maskImage(*cloud, show ? mask_ : std::vector<std::uint8_t>{}, colour) : QImage());
  last_preview_ms_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

void ColourTool::pickAt(qint64 index) {
  const auto cloud = workbench_->session()->cloud();
  panel_->setPicking(false);
  if (!cloud || index < 0 || static_cast<std::size_t>(index) >= cloud->size()) return;
  Rgb c;
  try {
    c = seam::colourAround(*cloud, static_cast<std::size_t>(index));
  } catch (const Error& e) {
    emit workbench_->status(QString::fromStdString(e.what()));
    return;
  }
  const SeamParams p = seam::rangesAround(c, panel_->params());
  panel_->setParams(p);
  int h, s, v;
  seam::rgbToHsv(c, h, s, v);
  emit workbench_->logMessage(
      LogLevel::Info, tr("Picked colour RGB %1 %2 %3 (HSV %4 %5 %6): ranges %7")
                          .arg(c.r).arg(c.g).arg(c.b).arg(h).arg(s).arg(v)
                          .arg(p.color_space == ColorSpace::Hsv
                                   ? tr("H %1-%2, S %3-%4, V %5-%6").arg(p.hue.min).arg(p.hue.max).arg(p.sat.min)
                                         .arg(p.sat.max).arg(p.val.min).arg(p.val.max)
                                   : tr("R %1-%2, G %3-%4, B %5-%6").arg(p.red.min).arg(p.red.max).arg(p.green.min)
                                         .arg(p.green.max).arg(p.blue.min).arg(p.blue.max)));
  preview();
}

void ColourTool::trim(int end, double metres) {
  const edit::PathEnd which = end == 0 ? edit::PathEnd::Start : edit::PathEnd::End;
  workbench_->applyPathEdit(
      [which, metres](const std::vector<OrientedPath>& paths) {
        std::vector<OrientedPath> out;
        for (const auto& p : paths) out.push_back(edit::trimPath(p, which, metres));
        return out;
      },
      (end == 0 ? tr("Trim the path's start by %1 mm") : tr("Trim the path's end by %1 mm")).arg(metres * 1000, 0, 'f', 1));
}

void ColourTool::exportPath() {
  if (workbench_->session()->paths().empty()) {
    emit workbench_->error(tr("Nothing to export"), tr("There is no colour-seam path: extract one first."));
    return;
  }
  auto* dialog = new PathExportDialog(*workbench_->session(), parent_);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { workbench_->exportPath(dialog->path(), dialog->robotFrame()); });
  dialog->open();
}

}  // namespace seamline::app
