#include "app/dialogs/robot_pose_grabs.h"

#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <memory>

#include "app/commands/replace_clouds_command.h"
#include "app/jobs/job_gate.h"
#include "app/qt_text.h"
#include "app/session.h"
#include "app/session_file.h"
#include "app/workbench.h"
#include "calib/hand_eye_io.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/progress.h"
#include "registration/merge_views.h"

namespace seamline::app {

namespace {

// A new file for a state of the grabs, beside the last grab.
QString statePath(const std::vector<PoseGrab>& grabs) {
  const QDir dir = QFileInfo(grabs.back().path).absoluteDir();
  const QString base = "robot-poses-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
  QString path = dir.filePath(base + ".pcd");
  for (int i = 2; QFileInfo::exists(path); ++i) path = dir.filePath(QString("%1-%2.pcd").arg(base).arg(i));
  return path;
}

// What the worker makes: the merged cloud and the merge's report.
struct Merged {
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  registration::MergeResult result;
  std::vector<std::size_t> points;  // finite points of each grab
};

void mergeGrabs(const std::vector<PoseGrab>& grabs, const Eigen::Isometry3d& hand_eye, bool refine, const QString& out,
                Progress& progress, Merged& merged) {
  std::vector<PointCloud> clouds;
  std::vector<Eigen::Isometry3d> flange;
  for (const PoseGrab& g : grabs) {
    clouds.push_back(loadCloud(g.path.toStdString()));
    flange.push_back(g.flange);
    progress.throwIfCancelled();
  }
  registration::MergeOptions options;
  options.refine = refine;
  merged.result = registration::mergeViews(clouds, flange, hand_eye, options, &progress);
  for (const auto& v : merged.result.views) merged.points.push_back(v.points);
  *merged.cloud = std::move(merged.result.cloud);
  saveCloudPcd(*merged.cloud, out.toStdString());  // atomically
}

QString correctionText(const registration::MergeResult& r) {
  QStringList moved;
  for (std::size_t k = 1; k < r.views.size(); ++k)
    moved << QObject::tr("capture %1 moved %2 mm, %3 deg")
                 .arg(k + 1)
                 .arg(r.views[k].correction_translation * 1000, 0, 'f', 2)
                 .arg(r.views[k].correction_rotation_deg, 0, 'f', 2);
  return QObject::tr("overlap rms %1 -> %2 mm; %3")
      .arg(r.overlap_rms_before * 1000, 0, 'f', 2)
      .arg(r.overlap_rms_after * 1000, 0, 'f', 2)
      .arg(moved.join(", "));
}
}  // namespace

RobotPoseGrabs::RobotPoseGrabs(Workbench* workbench, JobGate* jobs, QWidget* parent)
    : QGroupBox(tr("Robot poses (camera on the flange)"), parent), workbench_(workbench), jobs_(jobs) {
  setObjectName("robotPoses");
  setCheckable(true);
  setChecked(false);
  setToolTip(
      tr("Checked: each grab is placed in the robot base by its flange pose and the hand-eye transform, "
         "beside the grabs before it"));
  buildWidgets();
  connect(workbench_->session(), &Session::cloudChanged, this, &RobotPoseGrabs::sessionChanged);
}

void RobotPoseGrabs::buildWidgets() {
  auto* form = new QFormLayout(this);
  hand_eye_ = new QLineEdit(this);
  hand_eye_->setObjectName("handEyeFile");
  hand_eye_->setPlaceholderText(tr("the hand-eye YAML (Tools > Hand-eye calibration, or seamline-cli handeye)"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Hand-eye calibration"), QString(),
                                                   tr("Hand-eye (*.yaml *.yml);;All files (*)"));
    if (!f.isEmpty()) hand_eye_->setText(f);
  });
  auto* row = new QHBoxLayout;
  row->addWidget(hand_eye_, 1);
  row->addWidget(browse);
  form->addRow(tr("Hand-eye"), row);
  flange_ = new QLineEdit(this);
  flange_->setObjectName("nextFlange");
  flange_->setPlaceholderText(tr("the next grab's flange pose: x,y,z,qw,qx,qy,qz (m)"));
  auto* import = new QPushButton(tr("Import poses..."), this);
  import->setObjectName("importFlangePoses");
  connect(import, &QPushButton::clicked, this, [this] {
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Flange poses"), QString(), tr("CSV (*.csv);;All files (*)"));
    if (!f.isEmpty()) importFlangePoses(f);
  });
  queued_ = new QLabel(this);
  auto* row2 = new QHBoxLayout;
  row2->addWidget(flange_, 1);
  row2->addWidget(import);
  row2->addWidget(queued_);
  form->addRow(tr("Flange pose"), row2);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName("poseGrabs");
  table_->setHorizontalHeaderLabels({tr("capture"), tr("points"), tr("flange x, y, z mm")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMaximumHeight(140);
  form->addRow(table_);
  refine_ = new QCheckBox(tr("Refine by ICP over the overlap"), this);
  refine_->setChecked(true);
  merge_ = new QPushButton(tr("Merge captures"), this);
  merge_->setObjectName("mergeCaptures");
  merge_->setEnabled(false);
  connect(merge_, &QPushButton::clicked, this, &RobotPoseGrabs::merge);
  auto* row3 = new QHBoxLayout;
  row3->addWidget(refine_);
  row3->addStretch(1);
  row3->addWidget(merge_);
  form->addRow(row3);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  form->addRow(message_);
}

void RobotPoseGrabs::setHandEyeFile(const QString& path) { hand_eye_->setText(path); }
void RobotPoseGrabs::setNextFlange(const QString& row) { flange_->setText(row); }
void RobotPoseGrabs::setRefine(bool on) { refine_->setChecked(on); }
QString RobotPoseGrabs::message() const { return message_->text(); }

bool RobotPoseGrabs::importFlangePoses(const QString& path) {
  try {
    const std::vector<Eigen::Isometry3d> poses = calib::readFlangePosesCsv(path.toStdString());
    queue_.assign(poses.begin(), poses.end());
  } catch (const Error& e) {
    report(false, tr("Flange poses not imported: %1").arg(qs(e.what())));
    return false;
  }
  queued_->setText(tr("%1 queued").arg(queue_.size()));
  report(true, tr("%1 flange poses imported: the next grabs take them in order.").arg(queue_.size()));
  return true;
}

std::optional<Eigen::Isometry3d> RobotPoseGrabs::nextFlange(QString* why) {
  if (!queue_.empty()) {
    const Eigen::Isometry3d f = queue_.front();
    queue_.pop_front();
    queued_->setText(queue_.empty() ? QString() : tr("%1 queued").arg(queue_.size()));
    return f;
  }
  const QString text = flange_->text().trimmed();
  if (text.isEmpty()) {
    *why = tr("type the flange pose of this grab (x,y,z,qw,qx,qy,qz in m) or import the poses");
    return std::nullopt;
  }
  try {
    const auto poses = calib::parseFlangePosesCsv(text.toStdString(), "the flange pose");
    if (poses.size() == 1) return poses.front();
    *why = tr("the flange pose is one row x,y,z,qw,qx,qy,qz");
  } catch (const Error& e) {
    *why = qs(e.what());
  }
  return std::nullopt;
}

std::optional<Eigen::Isometry3d> RobotPoseGrabs::handEye(QString* why) const {
  if (hand_eye_->text().trimmed().isEmpty()) {
    *why = tr("choose the hand-eye YAML first (the camera in the flange)");
    return std::nullopt;
  }
  try {
    const calib::HandEyeFile f = calib::readHandEyeFile(hand_eye_->text().trimmed().toStdString());
    if (f.setup != calib::HandEyeSetup::EyeInHand) {
      *why = tr("the hand-eye file is an eye-to-hand calibration (a fixed camera): load it as the calibration");
      return std::nullopt;
    }
    return f.hand_eye;
  } catch (const Error& e) {
    *why = qs(e.what());
    return std::nullopt;
  }
}

std::vector<PoseGrab> RobotPoseGrabs::grabs() const {
  const auto& sources = workbench_->session()->sources();
  if (sources.size() != 1) return {};
  const auto it = states_.find(sources.front().path);
  return it == states_.end() ? std::vector<PoseGrab>{} : it->second.grabs;
}

void RobotPoseGrabs::addGrab(const QString& path) {
  QString why;
  const auto flange = nextFlange(&why);
  if (!flange) {
    report(false, tr("The grab %1 was not placed: %2.").arg(QFileInfo(path).fileName(), why));
    return;
  }
  std::vector<PoseGrab> all = grabs();
  all.push_back({QFileInfo(path).absoluteFilePath(), *flange, 0});
  run(std::move(all), false, tr("Add capture %1 at its robot pose").arg(grabs().size() + 1));
}

void RobotPoseGrabs::merge() {
  std::vector<PoseGrab> all = grabs();
  if (all.empty()) {
    report(false, tr("Nothing to merge: grab from the robot poses first."));
    return;
  }
  run(std::move(all), refine_->isChecked(), tr("Merge %1 captures").arg(grabs().size()));
}

void RobotPoseGrabs::run(std::vector<PoseGrab> grabs, bool refine, const QString& what) {
  QString why;
  const auto X = handEye(&why);
  if (!X) {
    report(false, tr("%1: not done: %2.").arg(what, why));
    return;
  }
  const QString out = statePath(grabs);
  auto merged = std::make_shared<Merged>();
  const bool started = jobs_->start(
      JobKind::MergeViews, what,
      [grabs, X = *X, refine, out, merged](Progress& p) { mergeGrabs(grabs, X, refine, out, p, *merged); },
      [this, grabs, refine, out, merged, what](const JobOutcome& outcome) mutable {
        if (!outcome.ok()) {
          report(false, tr("%1 failed: %2").arg(what, outcome.error));
          return;
        }
        for (std::size_t k = 0; k < grabs.size() && k < merged->points.size(); ++k) grabs[k].points = merged->points[k];
        states_[out] = State{grabs, refine};
        Session* s = workbench_->session();
        s->undoStack()->push(new ReplaceCloudsCommand(s, {CloudSource{out, QFileInfo(out).size(), fileSha256(out)}},
                                                      merged->cloud, what));
        QString text = tr("%1: %2 points in the robot base, saved as %3.")
                           .arg(what)
                           .arg(merged->cloud->size())
                           .arg(QFileInfo(out).fileName());
        if (refine) text += " " + correctionText(merged->result);
        for (const auto& w : merged->result.warnings) text += " " + qs(w);
        report(true, text);
        emit showCaptures(!refine);
      });
  if (!started) report(false, tr("%1: wait for \"%2\" to finish.").arg(what, jobs_->title()));
}

void RobotPoseGrabs::sessionChanged() {
  const auto& sources = workbench_->session()->sources();
  const auto it = sources.size() == 1 ? states_.find(sources.front().path) : states_.end();
  const std::vector<PoseGrab> g = it == states_.end() ? std::vector<PoseGrab>{} : it->second.grabs;
  table_->setRowCount(static_cast<int>(g.size()));
  for (int i = 0; i < table_->rowCount(); ++i) {
    const Eigen::Vector3d t = g[i].flange.translation() * 1000;
    const QString cells[3] = {QFileInfo(g[i].path).fileName(), QString::number(g[i].points),
                              QString("%1, %2, %3").arg(t.x(), 0, 'f', 1).arg(t.y(), 0, 'f', 1).arg(t.z(), 0, 'f', 1)};
    for (int c = 0; c < 3; ++c) table_->setItem(i, c, new QTableWidgetItem(cells[c]));
  }
  merge_->setEnabled(!g.empty());
  merge_->setText(it != states_.end() && it->second.merged ? tr("Merge again") : tr("Merge captures"));
}

void RobotPoseGrabs::report(bool ok, const QString& text) {
  message_->setText(text);
  message_->setStyleSheet(ok ? QString() : "color: #c62828;");
  emit finished(ok, text);
}

}  // namespace seamline::app
