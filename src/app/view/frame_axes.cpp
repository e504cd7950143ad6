#include "app/view/frame_axes.h"

#include <vtkAxesActor.h>
#include <vtkCaptionActor2D.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace seamline::app {

FrameAxes::FrameAxes(vtkRenderer* renderer, const std::string& name) : renderer_(renderer) {
  axes_ = vtkSmartPointer<vtkAxesActor>::New();
  axes_->SetAxisLabels(!name.empty());
  axes_->SetXAxisLabelText((name + " x").c_str());
  axes_->SetYAxisLabelText((name + " y").c_str());
  axes_->SetZAxisLabelText((name + " z").c_str());
  for (vtkCaptionActor2D* c :
       {axes_->GetXAxisCaptionActor2D(), axes_->GetYAxisCaptionActor2D(), axes_->GetZAxisCaptionActor2D()}) {
    c->GetTextActor()->SetTextScaleModeToNone();
    c->GetCaptionTextProperty()->SetFontSize(13);
    c->GetCaptionTextProperty()->ItalicOff();
    c->GetCaptionTextProperty()->ShadowOn();
  }
  axes_->PickableOff();
  // Left out of the camera's clipping range: the sensor's axes sit where the
  // reset view's camera is, and would otherwise fill the view.
  axes_->UseBoundsOff();
  axes_->VisibilityOff();
  renderer_->AddActor(axes_);
}

FrameAxes::~FrameAxes() { renderer_->RemoveActor(axes_); }

void FrameAxes::place(const Eigen::Vector3d& origin, const Eigen::Matrix3d& rotation, double length) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m->SetElement(r, c, rotation(r, c));
    m->SetElement(r, 3, origin[r]);
  }
  axes_->SetUserMatrix(m);
  axes_->SetTotalLength(length, length, length);
  axes_->SetShaftTypeToCylinder();
  axes_->SetCylinderRadius(0.02);
  axes_->SetConeRadius(0.2);
  placed_ = true;
}

void FrameAxes::setVisible(bool visible) { axes_->SetVisibility(visible && placed_); }

}  // namespace seamline::app
