#include "app/panels/inspector_panel.h"

#include "app/panels/joint_text.h"

#include <QAction>
#include <QSignalBlocker>

#include <cmath>

#include "app/session.h"
#include "app/workbench.h"
#include "core/angles.h"
#include "edges/edge_types.h"
#include "edit/line_ops.h"
#include "ui_inspector_panel.h"

namespace seamline::app {

namespace {
constexpr double kMm = 1000.0;
}  // namespace

InspectorPanel::InspectorPanel(Workbench* workbench, QWidget* parent)
    : QWidget(parent),
      ui_(std::make_unique<Ui::InspectorPanel>()),
      workbench_(workbench),
      session_(workbench->session()) {
  ui_->setupUi(this);
  // Narrow enough for the dock: a spin box sizes itself for its range's widest number.
  for (QDoubleSpinBox* s : findChildren<QDoubleSpinBox*>()) s->setMinimumWidth(60);
  for (QDoubleSpinBox* s : findChildren<QDoubleSpinBox*>()) s->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  // Room for the line and its joint, two lines: a wrapped label in a scroll
  // area is otherwise squeezed to one and both are cut.
  ui_->summary->setMinimumHeight(2 * ui_->summary->fontMetrics().lineSpacing() + 4);
  connect(session_, &Session::selectionChanged, this, &InspectorPanel::refresh);
  connect(session_, &Session::linesChanged, this, &InspectorPanel::refresh);
  connect(session_, &Session::detectionChanged, this, &InspectorPanel::refresh);
  connectTools();
  createToolActions();
  refresh();
}

InspectorPanel::~InspectorPanel() = default;

std::vector<int> InspectorPanel::selected() const { return session_->selection(); }

int InspectorPanel::current() const {
  const auto& s = session_->selection();
  return s.empty() ? -1 : s.front();
}

void InspectorPanel::setPickedPoint(const Eigen::Vector3d& p) {
  picked_ = p;
  ui_->picked->setText(
      tr("Picked: %1, %2, %3 mm").arg(p.x() * kMm, 0, 'f', 1).arg(p.y() * kMm, 0, 'f', 1).arg(p.z() * kMm, 0, 'f', 1));
}

void InspectorPanel::refresh() {
  refreshing_ = true;
  const edit::EditableLine* l = current() >= 0 ? session_->lines().find(current()) : nullptr;
  const std::size_t count = session_->selection().size();
  for (QWidget* w : {static_cast<QWidget*>(ui_->geometryBox), static_cast<QWidget*>(ui_->name)})
    w->setEnabled(l && count == 1);
  ui_->moveBox->setEnabled(l);
  ui_->rotateBox->setEnabled(l);
  ui_->deleteLines->setEnabled(l);
  ui_->split->setEnabled(l && count == 1);
  ui_->snap->setEnabled(l && count == 1);
  ui_->trimToPlane->setEnabled(l && count == 1 && session_->result());
  ui_->merge->setEnabled(count == 2);
  ui_->trimTo->setEnabled(count == 2);
  ui_->trimBoth->setEnabled(count == 2);
  ui_->addLine->setEnabled(session_->hasCloud());
  ui_->moveAlong->setEnabled(l && count == 1);
  for (QAction* a : tool_actions_)
    a->setEnabled(qobject_cast<QAbstractButton*>(a->property("button").value<QObject*>())->isEnabled());
  if (!l) {
    ui_->summary->setText(tr("Select a line in the view or the table (Ctrl+click for several)"));
    ui_->summary->setToolTip(QString());
    // Empty, not the last line's (or zero) values: nothing is selected.
    const QSignalBlocker blockName(ui_->name);
    ui_->name->clear();
    for (QDoubleSpinBox* spin : {ui_->startX, ui_->startY, ui_->startZ, ui_->endX, ui_->endY, ui_->endZ, ui_->length}) {
      const QSignalBlocker block(spin);
      spin->clear();
    }
    ui_->direction->clear();
    refreshing_ = false;
    return;
  }
  QString summary = count > 1 ? tr("%1 lines selected; the first: ").arg(count) : QString();
  summary += tr("line %1, %2, %3")
                 .arg(QString::fromStdString(edit::lineLabel(l->uid)), tr(edit::lineKind(*l).c_str()))
                 .arg(l->source == edit::LineSource::Hand ? tr("drawn or made by hand") : tr("detected"));
  if (l->edited) summary += tr(", edited");
  if (!l->drawn())
    summary += tr("\nJoint: %1 (confidence %2); fit-up: %3")
                   .arg(jointText(*l))
                   .arg(l->confidence, 0, 'f', 2)
                   .arg(fitUpText(*l));
  ui_->summary->setText(summary);
  ui_->summary->setToolTip(jointToolTip(*l));
  const QSignalBlocker blockName(ui_->name);
  ui_->name->setText(QString::fromStdString(l->name));
  const std::pair<QDoubleSpinBox*, double> values[] = {
      {ui_->startX, l->p0.x()}, {ui_->startY, l->p0.y()}, {ui_->startZ, l->p0.z()},  {ui_->endX, l->p1.x()},
      {ui_->endY, l->p1.y()},   {ui_->endZ, l->p1.z()},   {ui_->length, l->length()}};
  for (const auto& [spin, v] : values) {
    const QSignalBlocker block(spin);
    spin->setValue(v * kMm);
  }
  const Eigen::Vector3d d = l->length() > 0 ? Eigen::Vector3d((l->p1 - l->p0) / l->length()) : Eigen::Vector3d::Zero();
  // Azimuth in the sensor's x-z plane from +z, elevation towards -y (the sensor's up).
  const double azimuth = std::atan2(d.x(), d.z()) / kDeg, elevation = std::asin(std::clamp(-d.y(), -1.0, 1.0)) / kDeg;
  ui_->direction->setText(tr("(%1, %2, %3); azimuth %4 deg, elevation %5 deg")
                              .arg(d.x(), 0, 'f', 3)
                              .arg(d.y(), 0, 'f', 3)
                              .arg(d.z(), 0, 'f', 3)
                              .arg(azimuth, 0, 'f', 1)
                              .arg(elevation, 0, 'f', 1));
  const bool planes = l->normals[0].norm() > 0.5;
  ui_->alongAxis->setItemData(1, planes ? QVariant() : QVariant(0), Qt::UserRole - 1);  // disable the normals
  ui_->alongAxis->setItemData(2, planes ? QVariant() : QVariant(0), Qt::UserRole - 1);
  const QSignalBlocker blockPlanes(ui_->plane);
  const int previous = ui_->plane->currentIndex();
  ui_->plane->clear();
  if (const auto result = session_->result())
    for (const auto& p : result->planes)
      ui_->plane->addItem(tr("plane %1 (%2 points)").arg(p.id).arg(p.inliers.size()), p.id);
  if (previous >= 0 && previous < ui_->plane->count()) ui_->plane->setCurrentIndex(previous);
  refreshing_ = false;
}

void InspectorPanel::editEndpoint() {
  if (refreshing_ || current() < 0) return;
  const edit::EditableLine* l = session_->lines().find(current());
  if (!l) return;
  const Eigen::Vector3d p0(ui_->startX->value(), ui_->startY->value(), ui_->startZ->value());
  const Eigen::Vector3d p1(ui_->endX->value(), ui_->endY->value(), ui_->endZ->value());
  const int uid = l->uid;
  // Only the end whose fields changed moves (a spin box rounds to 0.01 mm).
  const bool first = (p0 / kMm - l->p0).norm() > 5e-6, second = (p1 / kMm - l->p1).norm() > 5e-6;
  if (first)
    workbench_->edits()->apply(
        [&](const edit::LineSet& s) { return edit::moveEndpoint(s, uid, edit::End::First, p0 / kMm); });
  if (second)
    workbench_->edits()->apply(
        [&](const edit::LineSet& s) { return edit::moveEndpoint(s, uid, edit::End::Second, p1 / kMm); });
  refresh();
}

void InspectorPanel::editLength() {
  if (refreshing_ || current() < 0) return;
  const edit::EditableLine* l = session_->lines().find(current());
  if (!l || std::abs(ui_->length->value() / kMm - l->length()) < 5e-6) return;
  const int uid = l->uid;
  const auto anchor = static_cast<edit::Anchor>(ui_->anchor->currentIndex());
  const double length = ui_->length->value() / kMm;
  workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::setLength(s, uid, length, anchor); });
  refresh();
}

void InspectorPanel::connectTools() {
  for (QDoubleSpinBox* s : {ui_->startX, ui_->startY, ui_->startZ, ui_->endX, ui_->endY, ui_->endZ})
    connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &InspectorPanel::editEndpoint);
  connect(ui_->length, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &InspectorPanel::editLength);
  connect(ui_->name, &QLineEdit::editingFinished, this, [this] {
    const edit::EditableLine* l = current() >= 0 ? session_->lines().find(current()) : nullptr;
    const std::string name = ui_->name->text().trimmed().toStdString();
    if (!l || l->name == name) return;
    workbench_->edits()->apply([&](const edit::LineSet& s) {
      edit::LineEdit e("Name line " + edit::lineLabel(l->uid) + " '" + name + "'");
      edit::EditableLine named = *s.find(l->uid);
      named.name = name;
      e.change(*s.find(l->uid), named);
      return e;
    });
  });
  connect(ui_->moveBy, &QPushButton::clicked, this, [this] {
    const Eigen::Vector3d by(ui_->dx->value() / kMm, ui_->dy->value() / kMm, ui_->dz->value() / kMm);
    const auto uids = selected();
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::translate(s, uids, by); });
  });
  connect(ui_->moveAlong, &QPushButton::clicked, this, [this] {
    const int uid = current();
    const auto axis = static_cast<edit::Axis>(ui_->alongAxis->currentIndex());
    const double distance = ui_->distance->value() / kMm;
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::translateAlong(s, uid, axis, distance); });
  });
  connect(ui_->rotate, &QPushButton::clicked, this, [this] {
    const auto uids = selected();
    const edit::EditableLine* l = session_->lines().find(current());
    if (!l) return;
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    switch (ui_->rotateAxis->currentIndex()) {
      case 0: axis = l->normals[0]; break;
      case 1: axis = l->normals[1]; break;
      case 2: axis = Eigen::Vector3d::UnitX(); break;
      case 3: axis = Eigen::Vector3d::UnitY(); break;
      default: axis = Eigen::Vector3d::UnitZ(); break;
    }
    edit::Pivot pivot;
    switch (ui_->pivot->currentIndex()) {
      case 1: pivot.kind = edit::Pivot::Kind::Start; break;
      case 2: pivot.kind = edit::Pivot::Kind::End; break;
      case 3:
        if (!picked_) {
          emit workbench_->notices()->status(tr("Click a point of the cloud first: it is the rotation's pivot"));
          return;
        }
        pivot = {edit::Pivot::Kind::Point, *picked_};
        break;
      default: break;
    }
    if (axis.norm() < 0.5) {
      emit workbench_->notices()->status(tr("A line drawn by hand has no planes: rotate it about a sensor axis"));
      return;
    }
    const double angle = ui_->angle->value() * kDeg;
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::rotate(s, uids, axis, angle, pivot); });
  });
  connect(ui_->deleteLines, &QPushButton::clicked, this, [this] {
    const auto uids = selected();
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::remove(s, uids); });
  });
  connect(ui_->addLine, &QPushButton::clicked, this, &InspectorPanel::addLineRequested);
}

QAction* InspectorPanel::toolAction(QAbstractButton* button, const char* name, const QString& text, const char* keys,
                                    const std::function<void()>& run) {
  auto* a = new QAction(text, this);
  a->setObjectName(name);
  a->setShortcut(QKeySequence(keys));
  a->setToolTip(button->toolTip().isEmpty() ? text : button->toolTip());
  a->setProperty("button", QVariant::fromValue<QObject*>(button));
  connect(a, &QAction::triggered, this, run);
  connect(button, &QAbstractButton::clicked, a, &QAction::trigger);
  tool_actions_ << a;
  return a;
}

void InspectorPanel::createToolActions() {
  toolAction(ui_->split, "actionSplit", tr("S&plit line"), "Ctrl+Shift+X", [this] {
    const edit::EditableLine* l = session_->lines().find(current());
    if (!l) return;
    const int uid = l->uid;
    const Eigen::Vector3d at = picked_ ? *picked_ : Eigen::Vector3d(0.5 * (l->p0 + l->p1));
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::split(s, uid, at); });
  });
  toolAction(ui_->merge, "actionMerge", tr("&Merge two lines"), "Ctrl+Shift+M", [this] {
    const auto uids = selected();
    if (uids.size() != 2) return;
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::merge(s, uids[0], uids[1]); });
  });
  toolAction(ui_->trimTo, "actionTrimTo", tr("&Trim first to second"), "Ctrl+Shift+T", [this] {
    const auto uids = selected();
    if (uids.size() != 2) return;
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::trimToLine(s, uids[0], uids[1]); });
  });
  toolAction(ui_->trimBoth, "actionTrimBoth", tr("Trim &both to their crossing"), "Ctrl+Shift+R", [this] {
    const auto uids = selected();
    if (uids.size() != 2) return;
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::trimBoth(s, uids[0], uids[1]); });
  });
  toolAction(ui_->trimToPlane, "actionTrimToPlane", tr("Trim to &plane"), "Ctrl+Shift+P", [this] {
    const auto result = session_->result();
    if (!result || ui_->plane->currentIndex() < 0) return;
    const int id = ui_->plane->currentData().toInt();
    const int uid = current();
    for (const auto& p : result->planes)
      if (p.id == id)
        workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::trimToPlane(s, uid, p.model); });
  });
  toolAction(ui_->snap, "actionSnapEnds", tr("S&nap ends"), "Ctrl+Shift+N", [this] {
    const int uid = current();
    std::vector<Eigen::Vector3d> corners;
    if (const auto result = session_->result())
      for (const auto& c : result->corners) corners.push_back(c.point);
    workbench_->edits()->apply([&](const edit::LineSet& s) { return edit::snapEnds(s, uid, corners, 0.01); });
  });
}

}  // namespace seamline::app
