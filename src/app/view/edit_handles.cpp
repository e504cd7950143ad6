#include "app/view/edit_handles.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkLineSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "app/view/glyph_actors.h"

namespace seamline::app {

namespace {

constexpr int kRingSegments = 72;

// Handles are finer and brighter than the line ends they sit on.
SphereGlyphStyle handleStyle(double radius, std::array<double, 3> rgb) {
  SphereGlyphStyle s;
  s.radius = radius;
  s.rgb = rgb;
  s.ambient = 0.4;
  s.theta_resolution = 16;
  s.phi_resolution = 12;
  return s;
}

vtkSmartPointer<vtkActor> tube(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, double r, double g,
                               double bl, double opacity) {
  auto source = vtkSmartPointer<vtkLineSource>::New();
  source->SetPoint1(a.data());
  source->SetPoint2(b.data());
  auto filter = vtkSmartPointer<vtkTubeFilter>::New();
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetRadius(radius);
  filter->SetNumberOfSides(12);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(filter->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, bl);
  actor->GetProperty()->SetOpacity(opacity);
  actor->PickableOff();
  return actor;
}

}  // namespace

EditHandles::EditHandles(vtkRenderer* renderer) : renderer_(renderer) {
  ring_points_ = vtkSmartPointer<vtkPoints>::New();
  ring_points_->SetNumberOfPoints(kRingSegments);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->InsertNextCell(kRingSegments + 1);
  for (int i = 0; i <= kRingSegments; ++i) cells->InsertCellPoint(i % kRingSegments);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(ring_points_);
  data->SetLines(cells);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  ring_ = vtkSmartPointer<vtkActor>::New();
  ring_->SetMapper(mapper);
  ring_->GetProperty()->SetColor(1.0, 0.85, 0.2);
  ring_->GetProperty()->SetLineWidth(3);
  ring_->GetProperty()->SetLighting(false);
  ring_->PickableOff();
  ring_->UseBoundsOff();
  ring_->VisibilityOff();
  renderer_->AddActor(ring_);
}

EditHandles::~EditHandles() {
  for (auto* a : {handles_.Get(), ring_.Get(), hover_.Get(), first_.Get()})
    if (a) renderer_->RemoveActor(a);
}

void EditHandles::setSelection(const edit::LineSet& lines, const std::vector<int>& selected, double radius) {
  if (handles_) renderer_->RemoveActor(handles_);
  handles_ = nullptr;
  ring_line_.reset();
  std::vector<Eigen::Vector3d> ends;
  for (int uid : selected)
    if (const edit::EditableLine* l = lines.find(uid)) {
      ends.push_back(l->p0);
      ends.push_back(l->p1);
      if (selected.size() == 1) ring_line_ = *l;
    }
  if (!ends.empty()) {
    handles_ = sphereGlyphActor(ends, handleStyle(radius * 2.4, {1.0, 0.9, 0.15}));
    handles_->SetVisibility(visible_);
    renderer_->AddActor(handles_);
  }
  if (ring_line_) ring_radius_ = std::max(0.02, 0.6 * ring_line_->length());
  ring_->SetVisibility(visible_ && ring_line_.has_value());
}

void EditHandles::setHover(const edit::EditableLine* line, double radius) {
  if (hover_) renderer_->RemoveActor(hover_);
  hover_ = nullptr;
  if (!line) return;
  hover_ = tube(line->p0, line->p1, radius * 1.5, 1, 1, 1, 0.45);
  hover_->SetVisibility(visible_);
  renderer_->AddActor(hover_);
}

void EditHandles::setFirstPoint(const std::optional<Eigen::Vector3d>& point, double radius) {
  if (first_) renderer_->RemoveActor(first_);
  first_ = nullptr;
  if (!point) return;
  first_ = sphereGlyphActor({*point}, handleStyle(radius * 2.0, {0.2, 0.9, 1.0}));
  renderer_->AddActor(first_);
}

Eigen::Vector3d EditHandles::ringCentre() const {
  return ring_line_ ? Eigen::Vector3d(0.5 * (ring_line_->p0 + ring_line_->p1)) : Eigen::Vector3d::Zero();
}

void EditHandles::orientRing(const Eigen::Vector3d& view_dir) {
  if (!ring_line_) return;
  const Eigen::Vector3d n = view_dir.normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  const Eigen::Vector3d c = ringCentre();
  for (int i = 0; i < kRingSegments; ++i) {
    const double t = 2 * M_PI * i / kRingSegments;
    const Eigen::Vector3d p = c + ring_radius_ * (std::cos(t) * u + std::sin(t) * v);
    ring_points_->SetPoint(i, p.data());
  }
  ring_points_->Modified();
}

void EditHandles::setVisible(bool visible) {
  visible_ = visible;
  if (handles_) handles_->SetVisibility(visible);
  if (hover_) hover_->SetVisibility(visible);
  ring_->SetVisibility(visible && ring_line_.has_value());
}

}  // namespace seamline::app
