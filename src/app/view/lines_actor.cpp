#include "app/view/lines_actor.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

#include "app/view/glyph_actors.h"

namespace seamline::app {

namespace {

struct Segments {
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> cells = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  Segments() { colors->SetNumberOfComponents(3); }
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const double* rgb) {
    const vtkIdType i = points->InsertNextPoint(a.data());
    const vtkIdType j = points->InsertNextPoint(b.data());
    const vtkIdType ids[2] = {i, j};
    cells->InsertNextCell(2, ids);
    colors->InsertNextTuple3(rgb[0] * 255, rgb[1] * 255, rgb[2] * 255);
  }
  vtkSmartPointer<vtkPolyData> polyData() const {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetLines(cells);
    pd->GetCellData()->SetScalars(colors);
    return pd;
  }
};

vtkSmartPointer<vtkActor> tubeActor(vtkPolyData* lines, double radius) {
  auto tube = vtkSmartPointer<vtkTubeFilter>::New();
  tube->SetInputData(lines);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(12);
  tube->CappingOn();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(tube->GetOutputPort());
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.15);
  actor->PickableOff();
  return actor;
}

}  // namespace

LinesActor::LinesActor(vtkRenderer* renderer) : renderer_(renderer) {}

LinesActor::~LinesActor() {
  for (auto* a : {tubes_.Get(), dropped_.Get(), highlight_.Get(), endpoints_.Get(), corners_.Get()})
    if (a) renderer_->RemoveActor(a);
}

void LinesActor::setLines(const edit::LineSet& lines, const std::vector<int>& selected, double radius) {
  for (auto* a : {tubes_.Get(), dropped_.Get(), highlight_.Get(), endpoints_.Get()})
    if (a) renderer_->RemoveActor(a);
  tubes_ = dropped_ = highlight_ = endpoints_ = nullptr;
  if (lines.empty()) return;
  Segments kept, dropped, chosen;
  std::vector<Eigen::Vector3d> ends;
  for (const auto& l : lines.lines()) {
    const bool isSelected = std::find(selected.begin(), selected.end(), l.uid) != selected.end();
    const double* type = l.concave ? SeamColors::concave : SeamColors::convex;
    if (l.kept) {
      kept.add(l.p0, l.p1, type);
    } else {
      // A dropped line keeps its type's hue, faded and thinner.
      double faded[3];
      for (int c = 0; c < 3; ++c) faded[c] = 0.45 * type[c] + 0.55 * SeamColors::dropped[c];
      dropped.add(l.p0, l.p1, faded);
    }
    if (isSelected) chosen.add(l.p0, l.p1, SeamColors::selected);
    ends.push_back(l.p0);
    ends.push_back(l.p1);
  }
  if (kept.cells->GetNumberOfCells() > 0) {
    tubes_ = tubeActor(kept.polyData(), radius);
    renderer_->AddActor(tubes_);
  }
  if (dropped.cells->GetNumberOfCells() > 0) {
    dropped_ = tubeActor(dropped.polyData(), radius * 0.6);
    renderer_->AddActor(dropped_);
  }
  if (chosen.cells->GetNumberOfCells() > 0) {
    highlight_ = tubeActor(chosen.polyData(), radius * 1.8);
    highlight_->GetProperty()->SetOpacity(0.75);
    renderer_->AddActor(highlight_);
  }
  endpoints_ = sphereGlyphActor(ends, {radius * 1.5, {0.95, 0.95, 0.95}});
  renderer_->AddActor(endpoints_);
  setVisible(lines_visible_, corners_visible_);
}

void LinesActor::setCorners(const std::vector<Eigen::Vector3d>& corners, double radius) {
  if (corners_) renderer_->RemoveActor(corners_);
  corners_ = nullptr;
  if (corners.empty()) return;
  const double* c = SeamColors::corner;
  corners_ = sphereGlyphActor(corners, {radius * 2.2, {c[0], c[1], c[2]}});
  renderer_->AddActor(corners_);
  setVisible(lines_visible_, corners_visible_);
}

void LinesActor::setVisible(bool lines, bool corners) {
  lines_visible_ = lines;
  corners_visible_ = corners;
  for (auto* a : {tubes_.Get(), dropped_.Get(), highlight_.Get(), endpoints_.Get()})
    if (a) a->SetVisibility(lines);
  if (corners_) corners_->SetVisibility(corners);
}

}  // namespace seamline::app
