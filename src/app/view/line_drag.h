#pragma once
// Dragging a line in the view, as geometry: an endpoint handle, the whole line,
// or the rotation ring, each free in the view plane, along the line (Shift), or
// on one of its planes (Ctrl). The drag's result is one LineEdit (one undo step),
// built from the lines as they were when the drag began.
#include <Eigen/Core>

#include "app/view/picking.h"
#include "edges/plane_model.h"
#include "edit/line_edit.h"
#include "edit/line_ops.h"

namespace seamline::app {

enum class DragKind { Endpoint, Line, Rotate };
enum class DragConstraint { ViewPlane, AlongLine, OnPlane };

struct LineDrag {
  DragKind kind = DragKind::Line;
  edit::EditableLine line;  // as it was when the drag began
  edit::End end = edit::End::First;
  Eigen::Vector3d grab = Eigen::Vector3d::Zero();       // the world point under the mouse at the start
  Eigen::Vector3d view_dir = Eigen::Vector3d::UnitZ();  // the camera's direction of projection, unit
  edges::PlaneModel plane;  // for DragConstraint::OnPlane: the line's plane facing the camera most
  bool has_plane = false;

  // Where the mouse ray puts the grabbed point under `constraint` (the grab
  // point itself when the ray runs parallel to what it must meet).
  Eigen::Vector3d target(const Ray& ray, DragConstraint constraint) const;
  // The edit from the start to `ray`; empty when nothing moved.
  edit::LineEdit edit(const edit::LineSet& set, const Ray& ray, DragConstraint constraint) const;
};

// The plane through `line` (one of its two, from their normals) that faces `view_dir` most.
bool facingPlane(const edit::EditableLine& line, const Eigen::Vector3d& view_dir, edges::PlaneModel& out);

}  // namespace seamline::app
