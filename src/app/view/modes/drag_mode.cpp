#include "app/view/modes/drag_mode.h"

#include <QString>

#include <algorithm>
#include <cmath>

#include "app/session.h"
#include "app/view/edit_handles.h"
#include "core/errors.h"

namespace seamline::app {

namespace {

DragConstraint constraintOf(const MouseState& m) {
  return m.shift ? DragConstraint::AlongLine : (m.ctrl ? DragConstraint::OnPlane : DragConstraint::ViewPlane);
}

// The point of the press ray at the depth of `p` (a press without a move moves nothing).
Eigen::Vector3d onRayAtDepth(const Ray& ray, const Eigen::Vector3d& view_dir, const Eigen::Vector3d& p) {
  const double den = view_dir.dot(ray.dir);
  return std::abs(den) > 1e-9 ? Eigen::Vector3d(ray.origin + (view_dir.dot(p - ray.origin) / den) * ray.dir) : p;
}

bool grabHandle(ModeHost* host, const ScreenProjection& proj, const Eigen::Vector2d& px, const Ray& ray, LineDrag& d) {
  const double ratio = host->pixelRatio();
  for (int uid : host->session()->selection()) {
    const edit::EditableLine* l = host->session()->lines().find(uid);
    if (!l) continue;
    for (edit::End end : {edit::End::First, edit::End::Second}) {
      const Eigen::Vector3d p = end == edit::End::First ? l->p0 : l->p1;
      Eigen::Vector2d s;
      if (proj.toScreen(p, s) && (s - px).norm() <= 9 * ratio) {
        d.kind = DragKind::Endpoint;
        d.line = *l;
        d.end = end;
        d.grab = onRayAtDepth(ray, d.view_dir, p);
        return true;
      }
    }
  }
  return false;
}

bool grabRing(ModeHost* host, const ScreenProjection& proj, const Eigen::Vector2d& px, const Ray& ray, LineDrag& d) {
  EditHandles* handles = host->handles();
  if (!handles->hasRing()) return false;
  const Eigen::Vector3d c = handles->ringCentre();
  const Eigen::Vector3d onRing = c + handles->ringRadius() * d.view_dir.unitOrthogonal();
  Eigen::Vector2d sc, sr;
  if (!proj.toScreen(c, sc) || !proj.toScreen(onRing, sr) ||
      std::abs((px - sc).norm() - (sr - sc).norm()) > 7 * host->pixelRatio())
    return false;
  d.kind = DragKind::Rotate;
  d.line = *host->session()->lines().find(host->session()->selection().front());
  d.grab = onRayAtDepth(ray, d.view_dir, c);
  return true;
}

bool grabLine(ModeHost* host, const MouseState& m, const Ray& ray, LineDrag& d) {
  const std::vector<int>& selected = host->session()->selection();
  const int uid = host->lineAt(QPoint(m.x, m.y) / host->pixelRatio());
  if (uid < 0 || std::find(selected.begin(), selected.end(), uid) == selected.end()) return false;
  const edit::EditableLine* l = host->session()->lines().find(uid);
  Eigen::Vector3d onLine, onRay;
  d.kind = DragKind::Line;
  d.line = *l;
  // The point of the press ray nearest to the line: on the ray, so that a press
  // without a move moves nothing.
  d.grab = edit::closestPoints(l->p0, l->p1, ray.origin, ray.origin + ray.dir, onLine, onRay)
               ? onRay
               : Eigen::Vector3d(0.5 * (l->p0 + l->p1));
  return true;
}

}  // namespace

std::optional<LineDrag> grabAt(ModeHost* host, const MouseState& m) {
  if (host->session()->selection().empty()) return std::nullopt;
  const ScreenProjection proj = host->projection();
  const Eigen::Vector2d px(m.x, m.y);
  const Ray ray = proj.ray(px);
  LineDrag d;
  d.view_dir = host->viewDirection();
  if (!grabHandle(host, proj, px, ray, d) && !grabRing(host, proj, px, ray, d) && !grabLine(host, m, ray, d))
    return std::nullopt;
  d.has_plane = facingPlane(d.line, d.view_dir, d.plane);
  return d;
}

DragMode::DragMode(ModeHost* host, const LineDrag& drag, const MouseState& press)
    : InteractionMode(host), drag_(drag), constraint_(constraintOf(press)), press_(press.x, press.y) {
  host_->setInteracting(true);
}

void DragMode::move(const MouseState& m) {
  constraint_ = constraintOf(m);
  Session* session = host_->session();
  edit::LineSet preview = session->lines();
  try {
    drag_.edit(preview, host_->projection().ray(Eigen::Vector2d(m.x, m.y)), constraint_).apply(preview);
  } catch (const Error& err) {
    host_->status(QString::fromStdString(err.what()));
    return;
  }
  session->setPreview(preview);
  host_->renderNow();
}

void DragMode::release(const MouseState& m) {
  Session* session = host_->session();
  session->setPreview(std::nullopt);
  host_->setInteracting(false);
  // The constraint of the last move: a key let go at the release does not jump the line.
  const DragConstraint constraint = constraint_;
  const LineDrag drag = drag_;
  ModeHost* host = host_;
  host->finishMode();  // this object goes after this call
  if ((QPoint(m.x, m.y) - press_).manhattanLength() <= 3) {
    // Hardly moved: a click on the selected line (Ctrl+click takes it out of the selection).
    host->click(QPoint(m.x, m.y) / host->pixelRatio(), m.ctrl);
    return;
  }
  edit::LineEdit e;
  try {
    e = drag.edit(session->lines(), host->projection().ray(Eigen::Vector2d(m.x, m.y)), constraint);
  } catch (const Error& err) {
    host->status(QString::fromStdString(err.what()));
    return;
  }
  if (!e.empty()) host->editFinished(e);
}

void DragMode::cancel() {
  host_->session()->setPreview(std::nullopt);
  host_->setInteracting(false);
}

}  // namespace seamline::app
