#include "app/view/glyph_actors.h"

#include <vtkActor.h>
#include <vtkGlyph3D.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>

namespace seamline::app {

vtkSmartPointer<vtkActor> sphereGlyphActor(const std::vector<Eigen::Vector3d>& centres, const SphereGlyphStyle& style) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const auto& c : centres) points->InsertNextPoint(c.data());
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetRadius(style.radius);
  sphere->SetThetaResolution(style.theta_resolution);
  sphere->SetPhiResolution(style.phi_resolution);
  auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
  glyphs->SetInputData(data);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->ScalingOff();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(style.rgb[0], style.rgb[1], style.rgb[2]);
  actor->GetProperty()->SetAmbient(style.ambient);
  actor->GetProperty()->SetDiffuse(style.diffuse);
  actor->PickableOff();
  return actor;
}

}  // namespace seamline::app
