#include "app/view/path_actor.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>

#include <algorithm>

#include "app/view/glyph_actors.h"

namespace seamline::app {

namespace {
// The path's own colour: none of the edge seams' orange and blue, nor a marker's red, green or blue.
constexpr double kPathRgb[3] = {1.0, 0.85, 0.1};
constexpr double kTangentRgb[3] = {0.2, 0.9, 0.3};
constexpr double kNormalRgb[3] = {0.2, 0.85, 1.0};
constexpr double kDroppedRgb[3] = {0.55, 0.55, 0.58};
constexpr double kSelectedRgb[3] = {1.0, 1.0, 1.0};

vtkSmartPointer<vtkActor> withMapper(vtkAlgorithmOutput* port, const double* rgb) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->PickableOff();
  return actor;
}

// Arrows of length `length` at `points` along `directions`.
vtkSmartPointer<vtkActor> arrows(const std::vector<Eigen::Vector3d>& at, const std::vector<Eigen::Vector3d>& dirs,
                                 double length, const double* rgb) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto vectors = vtkSmartPointer<vtkDoubleArray>::New();
  vectors->SetNumberOfComponents(3);
  vectors->SetName("direction");
  for (std::size_t i = 0; i < at.size(); ++i) {
    points->InsertNextPoint(at[i].data());
    vectors->InsertNextTuple(dirs[i].data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->GetPointData()->SetVectors(vectors);
  auto arrow = vtkSmartPointer<vtkArrowSource>::New();
  arrow->SetTipResolution(10);
  arrow->SetShaftResolution(8);
  arrow->SetShaftRadius(0.05);
  arrow->SetTipRadius(0.14);
  arrow->SetTipLength(0.3);
  auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
  glyphs->SetInputData(pd);
  glyphs->SetSourceConnection(arrow->GetOutputPort());
  glyphs->SetVectorModeToUseVector();
  glyphs->OrientOn();
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(length);
  return withMapper(glyphs->GetOutputPort(), rgb);
}
}  // namespace

PathActor::PathActor(vtkRenderer* renderer) : renderer_(renderer) {}

PathActor::~PathActor() { removeAll(); }

void PathActor::removeAll() {
  for (auto& a : actors_) renderer_->RemoveActor(a);
  actors_.clear();
  glyphs_ = 0;
}

vtkSmartPointer<vtkActor> PathActor::tube(const std::vector<const OrientedPath*>& paths, double radius,
                                          const double* rgb) const {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const OrientedPath* path : paths) {
    std::vector<vtkIdType> ids;
    for (const auto& p : path->points) ids.push_back(points->InsertNextPoint(p.position.data()));
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetLines(cells);
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputData(pd);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(12);
  tube->CappingOn();
  return withMapper(tube->GetOutputPort(), rgb);
}

void PathActor::setPaths(const std::vector<OrientedPath>& paths, double radius, int every,
                         const std::vector<int>& selected) {
  removeAll();
  every = std::max(1, every);
  std::vector<Eigen::Vector3d> at, tangents, normals, starts;
  // Kept, dropped (grey, as a dropped line) and selected (white, thicker) apart.
  std::vector<const OrientedPath*> kept, dropped, chosen;
  double length = 0;
  for (const auto& path : paths) {
    if (path.points.size() < 2) continue;
    const bool isSelected = std::find(selected.begin(), selected.end(), path.id) != selected.end();
    (isSelected ? chosen : path.kept ? kept : dropped).push_back(&path);
    if (!isSelected && !path.kept) continue;  // a dropped path: its tube only, no frames
    length = std::max(length, pathLength(path.points));
    starts.push_back(path.points.front().position);
    const std::size_t n = path.points.size();
    for (std::size_t i = 0; i < n; i += static_cast<std::size_t>(every)) {
      at.push_back(path.points[i].position);
      tangents.push_back(path.points[i].tangent);
      normals.push_back(path.points[i].normal);
    }
    if ((n - 1) % static_cast<std::size_t>(every) != 0) {
      at.push_back(path.points.back().position);
      tangents.push_back(path.points.back().tangent);
      normals.push_back(path.points.back().normal);
    }
  }
  if (kept.empty() && dropped.empty() && chosen.empty()) return;
  if (!kept.empty()) actors_.push_back(tube(kept, radius * 0.7, kPathRgb));
  if (!dropped.empty()) actors_.push_back(tube(dropped, radius * 0.7, kDroppedRgb));
  if (!chosen.empty()) actors_.push_back(tube(chosen, radius * 1.1, kSelectedRgb));

  // The start of travel: a sphere, so that a reversed path reads as such.
  if (starts.empty()) return addActors();
  SphereGlyphStyle start;
  start.radius = radius * 1.6;
  start.rgb = {kPathRgb[0], kPathRgb[1], kPathRgb[2]};
  start.ambient = 0.35;
  start.diffuse = 0.8;
  actors_.push_back(sphereGlyphActor(starts, start));

  // Long enough to read, short against the path.
  const double arrow = std::clamp(0.1 * length, 6 * radius, 0.05);
  actors_.push_back(arrows(at, tangents, arrow, kTangentRgb));
  actors_.push_back(arrows(at, normals, arrow, kNormalRgb));
  glyphs_ = static_cast<int>(at.size());
  addActors();
}

void PathActor::addActors() {
  for (auto& a : actors_) {
    a->SetVisibility(visible_);
    renderer_->AddActor(a);
  }
}

void PathActor::setVisible(bool visible) {
  visible_ = visible;
  for (auto& a : actors_) a->SetVisibility(visible);
}

}  // namespace seamline::app
