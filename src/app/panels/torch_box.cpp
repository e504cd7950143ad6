#include "app/panels/torch_box.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

#include "app/torch_check.h"

namespace seamline::app {

namespace {
QString mm(double m) { return std::isinf(m) ? QObject::tr("none") : QString::number(m * 1000, 'f', 1) + " mm"; }
}  // namespace

QString clearanceSummary(const SeamTorch& seam, double clearance) {
  if (!seam.error.empty()) return QObject::tr("no poses: %1").arg(QString::fromStdString(seam.error));
  if (!seam.checked) return QObject::tr("not checked");
  const poses::SeamClearance& c = seam.clearance;
  const QString nearest = std::isinf(c.nearest) ? QObject::tr("> %1").arg(mm(c.reach)) : mm(c.nearest);
  if (c.flagged.empty()) return QObject::tr("nearest %1").arg(nearest);
  return QObject::tr("nearest %1; %2 of %3 poses nearer than %4")
      .arg(nearest)
      .arg(c.flagged.size())
      .arg(seam.poses.size())
      .arg(mm(clearance));
}

QString suggestionText(const SeamTorch& seam) {
  const poses::SeamClearance& c = seam.clearance;
  if (!seam.checked || c.flagged.empty()) return {};
  if (!c.suggested)
    return QObject::tr(
        "No work and travel angle within the limits (config torch.work_limits, travel_limits) clears "
        "every pose: move the part, or weld this seam with another torch.");
  return QObject::tr("Clears at work %1\u00b0, travel %2\u00b0 (nearest %3).")
      .arg(c.work_angle_deg, 0, 'f', 1)
      .arg(c.travel_angle_deg, 0, 'f', 1)
      .arg(mm(c.suggested_nearest));
}

TorchBox::TorchBox(QWidget* parent) : QGroupBox(tr("Along the seam"), parent) {
  setObjectName("torchBox");
  auto* layout = new QVBoxLayout(this);
  auto* buttons = new QHBoxLayout;
  check_ = new QPushButton(tr("Check clearance"), this);
  check_->setObjectName("checkClearance");
  check_->setToolTip(
      tr("How near the torch comes to the part at every pose of the kept seams, leaving out the "
         "seam's own surroundings (config torch: section)"));
  apply_ = new QPushButton(tr("Apply suggestion"), this);
  apply_->setObjectName("applySuggestion");
  apply_->setToolTip(tr("Give the seam shown the suggested work and travel angles (one undo step)"));
  apply_->setEnabled(false);
  buttons->addWidget(check_);
  buttons->addWidget(apply_);
  layout->addLayout(buttons);
  summary_ = new QLabel(this);
  summary_->setObjectName("clearanceSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("torchSlider");
  slider_->setToolTip(tr("Move the torch along the seam in the 3D view"));
  slider_->setFocusPolicy(Qt::StrongFocus);  // the wheel moves it only once clicked (as the fields)
  layout->addWidget(slider_);
  pose_ = new QLabel(this);
  pose_->setObjectName("torchPose");
  pose_->setWordWrap(true);
  layout->addWidget(pose_);
  connect(check_, &QPushButton::clicked, this, &TorchBox::checkRequested);
  connect(apply_, &QPushButton::clicked, this, &TorchBox::applyRequested);
  connect(slider_, &QSlider::valueChanged, this, &TorchBox::poseChosen);
  showSeam(nullptr, 0, {}, tr("No kept seam."));
}

QString TorchBox::summary() const { return summary_->text(); }
QString TorchBox::poseText() const { return pose_->text(); }
int TorchBox::pose() const { return slider_->value(); }

void TorchBox::showSeam(const SeamTorch* seam, double clearance, const QString& label, const QString& none_reason) {
  const int count = seam ? static_cast<int>(seam->poses.size()) : 0;
  {
    const QSignalBlocker block(slider_);
    if (slider_->maximum() != std::max(0, count - 1)) {
      slider_->setRange(0, std::max(0, count - 1));
      slider_->setValue(count > 2 ? 1 : 0);  // the first weld pose
    }
  }
  slider_->setEnabled(count > 0);
  if (!seam) {
    summary_->setText(none_reason);
    apply_->setEnabled(false);
    pose_->clear();
    return;
  }
  const QString suggestion = suggestionText(*seam);
  summary_->setText(tr("Seam %1: %2").arg(label, clearanceSummary(*seam, clearance)) +
                    (suggestion.isEmpty() ? QString() : "\n" + suggestion));
  apply_->setEnabled(seam->checked && seam->clearance.suggested);
}

void TorchBox::setPoseText(const QString& text) { pose_->setText(text); }

void TorchBox::setChecking(bool running) {
  check_->setEnabled(!running);
  check_->setText(running ? tr("Checking...") : tr("Check clearance"));
}

}  // namespace seamline::app
