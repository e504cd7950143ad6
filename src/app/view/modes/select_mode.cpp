#include "app/view/modes/select_mode.h"

#include <QObject>

#include <algorithm>

#include "app/session.h"
#include "app/view/cloud_actor.h"
#include "app/view/edit_handles.h"
#include "app/view/modes/box_mode.h"
#include "app/view/modes/drag_mode.h"

namespace seamline::app {

bool SelectMode::press(const MouseState& m) {
  if ((m.ctrl && m.shift) || m.alt) {
    host_->switchTo(std::make_unique<BoxMode>(host_, m));
    return true;
  }
  std::optional<LineDrag> drag = grabAt(host_, m);
  if (!drag) return false;
  host_->switchTo(std::make_unique<DragMode>(host_, *drag, m));
  return true;
}

void SelectMode::click(const QPoint& pixel, bool ctrl) {
  Session* session = host_->session();
  const int uid = host_->lineAt(pixel);
  if (uid < 0) {
    if (!ctrl) {
      session->setSelection({});
      session->setPathSelection({});
    }
    showPoint(pixel);
    return;
  }
  std::vector<int> selection = session->selection();
  const auto it = std::find(selection.begin(), selection.end(), uid);
  if (ctrl && it != selection.end())
    selection.erase(it);
  else if (ctrl)
    selection.push_back(uid);
  else
    selection = {uid};
  if (!ctrl) session->setPathSelection({});  // a click picks this line alone
  session->setSelection(selection);
  const edit::EditableLine* l = session->lines().find(uid);
  host_->status(QObject::tr("Line %1: %2 mm, %3")
                    .arg(QString::fromStdString(edit::lineLabel(uid)))
                    .arg(l->length() * 1000, 0, 'f', 1)
                    .arg(QObject::tr(edit::lineKind(*l).c_str())));
}

void SelectMode::showPoint(const QPoint& pixel) {
  const auto cloud = host_->session()->cloud();
  if (!cloud) return;
  const std::int64_t i = host_->pointAt(pixel);
  if (i < 0) {
    host_->status(QObject::tr("No point there"));
    return;
  }
  const Eigen::Vector3d p = cloud->points[static_cast<std::size_t>(i)].cast<double>();
  const int plane = host_->cloudActor()->planeOf(static_cast<std::size_t>(i));
  host_->status(QObject::tr("Point %1: x %2  y %3  z %4 mm%5")
                    .arg(i)
                    .arg(p.x() * 1000, 0, 'f', 1)
                    .arg(p.y() * 1000, 0, 'f', 1)
                    .arg(p.z() * 1000, 0, 'f', 1)
                    .arg(plane >= 0 ? QObject::tr(", plane %1").arg(plane) : QObject::tr(", no plane")));
  host_->pointPicked(p, plane);
}

void SelectMode::hover(const MouseState& m) {
  const int uid = host_->lineAt(QPoint(m.x, m.y) / host_->pixelRatio());
  if (uid == hover_uid_) return;
  hover_uid_ = uid;
  host_->handles()->setHover(uid >= 0 ? host_->shownLines().find(uid) : nullptr, host_->tubeRadius());
  host_->requestRender();
}

void SelectMode::linesChanged() {
  if (hover_uid_ < 0 || host_->shownLines().find(hover_uid_)) return;
  hover_uid_ = -1;
  host_->handles()->setHover(nullptr, host_->tubeRadius());
}

void SelectMode::cancel() {
  hover_uid_ = -1;
  host_->handles()->setHover(nullptr, host_->tubeRadius());
}

}  // namespace seamline::app
