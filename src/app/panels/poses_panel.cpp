#include "app/panels/poses_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include <cmath>

#include "app/seam_paths.h"
#include "app/session.h"
#include "core/errors.h"
#include "edit/line_set.h"

namespace seamline::app {

namespace {

QString capitalised(QString s) {
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

// The torch fields: what a person types (deg, mm) and where it goes (deg, m).
struct FieldInfo {
  const char* name;  // object name suffix: "defaultWorkAngle", "seamWorkAngle"
  const char* label;
  const char* unit;
  double lo, hi, scale;  // scale: shown value = stored value * scale
  int decimals;
  double poses::PoseOptions::*member;
};

const FieldInfo kFields[PosesPanel::FieldCount] = {
    {"WorkAngle", "Work angle", " deg", -89.9, 89.9, 1, 1, &poses::PoseOptions::work_angle_deg},
    {"TravelAngle", "Travel angle (+ push)", " deg", -89.9, 89.9, 1, 1, &poses::PoseOptions::travel_angle_deg},
    {"Step", "Step", " mm", 0.1, 10000, 1000, 1, &poses::PoseOptions::step},
    {"Approach", "Standoff, approach", " mm", 0.1, 10000, 1000, 1, &poses::PoseOptions::standoff},
    {"Retreat", "Standoff, retreat", " mm", 0, 10000, 1000, 1, &poses::PoseOptions::retreat_standoff},
};

QString number(double v) { return QString::number(v, 'g', 6); }

}  // namespace

PosesPanel::PosesPanel(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
  setObjectName("posesPanel");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildPoseGroup(tr("Defaults for all seams"), defaults_, false));
  layout->addWidget(buildPoseGroup(tr("Selected seam"), seam_, true));
  layout->addWidget(buildProgramGroup());
  message_ = new QLabel(this);
  message_->setObjectName("posesMessage");
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00020;");
  layout->addWidget(message_);
  layout->addStretch(1);
  connect(session_, &Session::weldChanged, this, &PosesPanel::refresh);
  connect(session_, &Session::selectionChanged, this, &PosesPanel::refresh);
  connect(session_, &Session::pathSelectionChanged, this, &PosesPanel::refresh);
  connect(session_, &Session::pathsChanged, this, &PosesPanel::refresh);
  connect(session_, &Session::linesChanged, this, &PosesPanel::refresh);
  refresh();
}

QGroupBox* PosesPanel::buildPoseGroup(const QString& title, std::array<QDoubleSpinBox*, FieldCount>& fields,
                                      bool seam) {
  auto* box = new QGroupBox(title, this);
  auto* form = new QFormLayout(box);
  if (seam) {
    seamLabel_ = new QLabel(box);
    seamLabel_->setObjectName("posesSeamLabel");
    seamLabel_->setWordWrap(true);
    form->addRow(seamLabel_);
    own_ = new QCheckBox(tr("Own settings (otherwise the defaults)"), box);
    own_->setObjectName("posesOwnSettings");
    form->addRow(own_);
    connect(own_, &QCheckBox::toggled, this, &PosesPanel::ownToggled);
  }
  for (int f = 0; f < FieldCount; ++f) {
    const FieldInfo& info = kFields[f];
    auto* spin = new QDoubleSpinBox(box);
    spin->setObjectName(QString(seam ? "seam" : "default") + info.name);
    spin->setRange(info.lo, info.hi);
    spin->setDecimals(info.decimals);
    spin->setSuffix(info.unit);
    spin->setKeyboardTracking(false);  // a typed value commits on Enter or focus out: one undo step
    if (f == Retreat) spin->setSpecialValueText(tr("as the approach"));
    form->addRow(tr(info.label), spin);
    fields[static_cast<std::size_t>(f)] = spin;
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, f, seam] {
      if (syncing_) return;
      seam ? seamEdited(static_cast<Field>(f)) : defaultEdited(static_cast<Field>(f));
    });
  }
  if (seam) {
    reverse_ = new QCheckBox(tr("Reverse (weld from the line's end to its start)"), box);
    reverse_->setObjectName("posesReverse");
    form->addRow(reverse_);
    connect(reverse_, &QCheckBox::toggled, this, &PosesPanel::reverseToggled);
  }
  return box;
}

QGroupBox* PosesPanel::buildProgramGroup() {
  auto* box = new QGroupBox(tr("Program (RAPID, URScript)"), this);
  auto* form = new QFormLayout(box);
  auto text = [&](const char* name, const QString& label) {
    auto* edit = new QLineEdit(box);
    edit->setObjectName(name);
    form->addRow(label, edit);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit] {
      if (!syncing_) programEdited(edit);
    });
    return edit;
  };
  name_ = text("posesProgramName", tr("Module / program name"));
  tool_ = text("posesTool", tr("Tool (tooldata)"));
  wobj_ = text("posesWorkObject", tr("Work object (wobjdata)"));
  auto spin = [&](const char* name, const QString& label, double lo, const char* unit) {
    auto* s = new QDoubleSpinBox(box);
    s->setObjectName(name);
    s->setRange(lo, 10000);
    s->setDecimals(1);
    s->setSuffix(unit);
    s->setKeyboardTracking(false);
    form->addRow(label, s);
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, s] {
      if (!syncing_) programEdited(s);
    });
    return s;
  };
  speed_ = spin("posesWeldSpeed", tr("Weld speed"), 0.1, " mm/s");
  zone_ = spin("posesZone", tr("Zone (corner blend, 0 = fine)"), 0, " mm");
  return box;
}

QString PosesPanel::message() const { return message_->text(); }

QString PosesPanel::seamName() const {
  if (uid_ < kPathSeamKeyBase) return tr("line %1").arg(QString::fromStdString(edit::lineLabel(uid_)));
  const OrientedPath* p = findPath(session_->paths(), uid_ - kPathSeamKeyBase);
  return tr("path %1").arg(p ? QString::fromStdString(pathLabel(*p)) : QString::number(uid_ - kPathSeamKeyBase));
}

void PosesPanel::refresh() {
  syncing_ = true;
  const WeldSettings& w = session_->weld();
  for (int f = 0; f < FieldCount; ++f) defaults_[f]->setValue(w.defaults.*kFields[f].member * kFields[f].scale);
  const std::vector<int>& selection = session_->selection();
  const edit::EditableLine* line = selection.empty() ? nullptr : session_->lines().find(selection.front());
  // No line selected: the first selected path seam (keyed apart from the lines).
  const OrientedPath* path = line || session_->pathSelection().empty()
                                 ? nullptr
                                 : findPath(session_->paths(), session_->pathSelection().front());
  uid_ = line ? line->uid : path ? pathSeamKey(path->id) : -1;
  const bool own = uid_ >= 0 && w.hasOwn(uid_);
  const poses::SeamSettings s = uid_ >= 0 ? w.forSeam(uid_) : poses::SeamSettings{w.defaults, false};
  if (line)
    seamLabel_->setText(
        tr("Line %1: %2, %3 mm")
            .arg(QString::fromStdString(edit::lineLabel(uid_)), QString::fromStdString(edit::lineKind(*line)))
            .arg(line->length() * 1000, 0, 'f', 1));
  else if (path)
    seamLabel_->setText(tr("Path %1: %2, %3 mm")
                            .arg(QString::fromStdString(pathLabel(*path)), QString::fromStdString(pathKind(*path)))
                            .arg(pathLength(path->points) * 1000, 0, 'f', 1));
  else
    seamLabel_->setText(tr("Select a seam in the lines table or the view to give it settings of its own."));
  own_->setEnabled(uid_ >= 0);
  own_->setChecked(own);
  for (int f = 0; f < FieldCount; ++f) {
    seam_[f]->setValue(s.pose.*kFields[f].member * kFields[f].scale);
    seam_[f]->setEnabled(own);
  }
  reverse_->setChecked(s.reverse);
  reverse_->setEnabled(own);
  name_->setText(QString::fromStdString(w.program.name));
  tool_->setText(QString::fromStdString(w.program.tool));
  wobj_->setText(QString::fromStdString(w.program.wobj));
  speed_->setValue(w.program.weld_speed * 1000);
  zone_->setValue(w.program.blend * 1000);
  syncing_ = false;
}

void PosesPanel::request(WeldSettings after, const QString& text) {
  if (after == session_->weld()) return;
  try {
    poses::validatePoseOptions(after.defaults);
    for (const auto& [uid, s] : after.seams) poses::validatePoseOptions(s.pose);
    poses::validateProgramOptions(after.program);
  } catch (const Error& e) {
    message_->setText(QString::fromStdString(e.what()));
    refresh();  // the fields show what the session has
    return;
  }
  message_->clear();
  emit changeRequested(after, text);
}

void PosesPanel::defaultEdited(Field f) {
  WeldSettings w = session_->weld();
  w.defaults.*kFields[f].member = defaults_[f]->value() / kFields[f].scale;
  request(w, tr("Set the default %1 to %2%3")
                 .arg(tr(kFields[f].label).toLower(), number(defaults_[f]->value()), kFields[f].unit));
}

void PosesPanel::seamEdited(Field f) {
  if (uid_ < 0 || !session_->weld().hasOwn(uid_)) return;
  WeldSettings w = session_->weld();
  w.seams[uid_].pose.*kFields[f].member = seam_[f]->value() / kFields[f].scale;
  request(w, tr("Set the %1 of %2 to %3%4")
                 .arg(tr(kFields[f].label).toLower(), seamName(), number(seam_[f]->value()), kFields[f].unit));
}

void PosesPanel::ownToggled(bool on) {
  if (syncing_ || uid_ < 0) return;
  WeldSettings w = session_->weld();
  if (on) {
    w.seams[uid_] = poses::SeamSettings{w.defaults, false};  // starts from the defaults
    request(w, tr("Own weld settings for %1").arg(seamName()));
  } else {
    w.seams.erase(uid_);
    request(w, tr("%1 back to the default weld settings").arg(capitalised(seamName())));
  }
}

void PosesPanel::reverseToggled(bool on) {
  if (syncing_ || uid_ < 0 || !session_->weld().hasOwn(uid_)) return;
  WeldSettings w = session_->weld();
  w.seams[uid_].reverse = on;
  request(w, on ? tr("Reverse %1").arg(seamName()) : tr("%1 forward again").arg(capitalised(seamName())));
}

void PosesPanel::programEdited(QWidget* field) {
  // Only the field edited changes: the others keep the session's exact values.
  WeldSettings w = session_->weld();
  poses::ProgramOptions& p = w.program;
  if (field == name_) p.name = name_->text().trimmed().toStdString();
  if (field == tool_) p.tool = tool_->text().trimmed().toStdString();
  if (field == wobj_) p.wobj = wobj_->text().trimmed().toStdString();
  if (field == speed_) p.weld_speed = speed_->value() / 1000;
  if (field == zone_) p.blend = zone_->value() / 1000;
  request(w, tr("Change the program's %1")
                 .arg(field == name_    ? tr("name")
                      : field == tool_  ? tr("tool")
                      : field == wobj_  ? tr("work object")
                      : field == speed_ ? tr("weld speed")
                                        : tr("zone")));
}

}  // namespace seamline::app
