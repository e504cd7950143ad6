#include "app/panels/passthrough_panel.h"

#include <cmath>
#include <limits>

#include "ui_passthrough_panel.h"

namespace seamline::app {

// Metres, as the pass-through parameters it writes (the parameters panel shows
// passthrough.x/y/z and max_range in metres too), to the tenth of a millimetre.
PassThroughPanel::PassThroughPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::PassThroughPanel>()) {
  ui_->setupUi(this);
  for (QDoubleSpinBox* s : {ui_->xMin, ui_->xMax, ui_->yMin, ui_->yMax, ui_->zMin, ui_->zMax})
    connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
      if (!updating_) emit boxEdited(box());
    });
  connect(ui_->maxRange, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
    if (!updating_) emit maxRangeEdited();
  });
  connect(ui_->apply, &QPushButton::clicked, this, &PassThroughPanel::applyRequested);
  connect(ui_->fromParameters, &QPushButton::clicked, this, &PassThroughPanel::fromParametersRequested);
  connect(ui_->wholeCloud, &QPushButton::clicked, this, &PassThroughPanel::wholeCloudRequested);
}

PassThroughPanel::~PassThroughPanel() = default;

void PassThroughPanel::setBox(const Eigen::AlignedBox3d& b) {
  updating_ = true;
  ui_->xMin->setValue(b.min().x());
  ui_->xMax->setValue(b.max().x());
  ui_->yMin->setValue(b.min().y());
  ui_->yMax->setValue(b.max().y());
  ui_->zMin->setValue(b.min().z());
  ui_->zMax->setValue(b.max().z());
  updating_ = false;
}

void PassThroughPanel::setMaxRange(double metres) {
  updating_ = true;
  ui_->maxRange->setValue(std::isfinite(metres) ? metres : 0.0);
  updating_ = false;
}

Eigen::AlignedBox3d PassThroughPanel::box() const {
  const Eigen::Vector3d lo(ui_->xMin->value(), ui_->yMin->value(), ui_->zMin->value());
  const Eigen::Vector3d hi(ui_->xMax->value(), ui_->yMax->value(), ui_->zMax->value());
  return Eigen::AlignedBox3d(lo.cwiseMin(hi), lo.cwiseMax(hi));
}

PassThroughParams PassThroughPanel::params() const {
  const Eigen::AlignedBox3d b = box();
  PassThroughParams p;
  p.enabled = true;
  p.x = {b.min().x(), b.max().x()};
  p.y = {b.min().y(), b.max().y()};
  p.z = {b.min().z(), b.max().z()};
  p.max_range = ui_->maxRange->value() > 0 ? ui_->maxRange->value() : std::numeric_limits<double>::infinity();
  return p;
}

void PassThroughPanel::setKept(std::size_t kept, std::size_t total) {
  ui_->kept->setText(tr("Kept: %1 of %2 points (%3 %)")
                         .arg(kept)
                         .arg(total)
                         .arg(total ? 100.0 * double(kept) / double(total) : 0.0, 0, 'f', 1));
}

}  // namespace seamline::app
