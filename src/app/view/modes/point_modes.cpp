#include "app/view/modes/point_modes.h"

#include <QObject>
#include <QWidget>

#include <limits>

#include "app/session.h"
#include "app/view/edit_handles.h"
#include "app/view/scene_view.h"

namespace seamline::app {

AddLineMode::AddLineMode(ModeHost* host) : InteractionMode(host) {
  host_->handles()->setFirstPoint(std::nullopt, host_->tubeRadius());
  host_->surface()->setCursor(Qt::CrossCursor);
  host_->status(QObject::tr("Add line: click the first point on the cloud (Esc cancels)"));
}

void AddLineMode::click(const QPoint& pixel, bool) {
  const std::int64_t i = host_->pointAt(pixel);
  if (i < 0) {
    host_->status(QObject::tr("Add line: no point there; click on the cloud (Esc cancels)"));
    return;
  }
  const Eigen::Vector3d p = host_->session()->cloud()->points[static_cast<std::size_t>(i)].cast<double>();
  if (!first_) {
    first_ = p;
    host_->handles()->setFirstPoint(p, host_->tubeRadius());
    host_->requestRender();
    host_->status(QObject::tr("Add line: click the second point"));
    return;
  }
  const Eigen::Vector3d p0 = *first_;
  host_->handles()->setFirstPoint(std::nullopt, host_->tubeRadius());
  host_->surface()->unsetCursor();
  ModeHost* host = host_;
  host->finishMode();
  // The prompt goes: the line is made (or the reason it is not comes after this).
  host->status(QObject::tr("Add line: a line of %1 mm drawn").arg((p - p0).norm() * 1000, 0, 'f', 1));
  host->lineDrawn(p0, p);
}

void AddLineMode::cancel() {
  host_->handles()->setFirstPoint(std::nullopt, host_->tubeRadius());
  host_->surface()->unsetCursor();
  host_->status(QObject::tr("Add line: cancelled"));
  host_->requestRender();
}

PickMode::PickMode(ModeHost* host, PickPurpose purpose, const QString& prompt)
    : InteractionMode(host), purpose_(purpose) {
  host_->surface()->setCursor(Qt::CrossCursor);
  host_->status(prompt + QObject::tr(" (Esc cancels)"));
}

void PickMode::click(const QPoint& pixel, bool) {
  const auto cloud = host_->session()->cloud();
  const std::int64_t i = cloud ? host_->pointAt(pixel) : -1;
  // A sensor point may lie where the sensor saw nothing (a corner): the tool decides.
  if (i < 0 && purpose_ != PickPurpose::SensorPoint) {
    host_->status(QObject::tr("No point there: click on the cloud (Esc cancels)"));
    return;
  }
  host_->surface()->unsetCursor();
  const Eigen::Vector3d p = i >= 0 ? Eigen::Vector3d(cloud->points[static_cast<std::size_t>(i)].cast<double>())
                                   : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const PickPurpose purpose = purpose_;
  ModeHost* host = host_;
  host->finishMode();
  host->toolPointPicked(purpose, i, p, pixel);
}

void PickMode::cancel() {
  host_->surface()->unsetCursor();
  host_->status(QObject::tr("Pick: cancelled"));
}

}  // namespace seamline::app
