#include "app/view/modes/box_mode.h"

#include <QObject>
#include <QRubberBand>

#include "app/session.h"

namespace seamline::app {

BoxMode::BoxMode(ModeHost* host, const MouseState& press)
    : InteractionMode(host), origin_(QPoint(press.x, press.y) / host->pixelRatio()) {
  host_->band()->setGeometry(QRect(origin_, QSize()));
  host_->band()->show();
}

void BoxMode::move(const MouseState& m) {
  host_->band()->setGeometry(QRect(origin_, QPoint(m.x, m.y) / host_->pixelRatio()).normalized());
}

void BoxMode::release(const MouseState&) {
  const QRect box = host_->band()->geometry();
  host_->band()->hide();
  const ScreenProjection proj = host_->projection();
  const double ratio = host_->pixelRatio();
  Session* session = host_->session();
  std::vector<int> selection;
  for (const auto& l : session->lines().lines()) {
    Eigen::Vector2d a, b;
    if (!proj.toScreen(l.p0, a) || !proj.toScreen(l.p1, b)) continue;
    if (box.contains(QPoint(int(a.x() / ratio), int(a.y() / ratio))) &&
        box.contains(QPoint(int(b.x() / ratio), int(b.y() / ratio))))
      selection.push_back(l.uid);
  }
  session->setPathSelection({});
  session->setSelection(selection);
  host_->status(QObject::tr("%1 line(s) selected").arg(session->selection().size()));
  host_->finishMode();
}

void BoxMode::cancel() { host_->band()->hide(); }

}  // namespace seamline::app
