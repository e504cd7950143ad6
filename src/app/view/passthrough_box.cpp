#include "app/view/passthrough_box.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>

namespace seamline::app {

PassThroughBox::PassThroughBox(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer) {
  widget_ = vtkSmartPointer<vtkBoxWidget2>::New();
  widget_->SetInteractor(interactor);
  // Not the renderer under the mouse: with none there, VTK would take the window's first (the cloud's).
  widget_->SetDefaultRenderer(renderer);
  auto rep = vtkSmartPointer<vtkBoxRepresentation>::New();
  rep->SetPlaceFactor(1.0);
  rep->GetOutlineProperty()->SetColor(0.3, 0.9, 1.0);
  rep->GetOutlineProperty()->SetLineWidth(2);
  rep->GetFaceProperty()->SetOpacity(0.08);
  rep->GetSelectedFaceProperty()->SetOpacity(0.25);
  rep->HandlesOn();
  widget_->SetRepresentation(rep);
  // The limits are per axis of the cloud's frame: the box moves and stretches, it never turns.
  widget_->RotationEnabledOff();
  callback_ = vtkSmartPointer<vtkCallbackCommand>::New();
  callback_->SetClientData(this);
  callback_->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* box = static_cast<PassThroughBox*>(self);
    if (box->onChanged) box->onChanged(box->box());
  });
  widget_->AddObserver(vtkCommand::InteractionEvent, callback_);
  widget_->AddObserver(vtkCommand::EndInteractionEvent, callback_);
}

PassThroughBox::~PassThroughBox() { widget_->Off(); }

void PassThroughBox::setBox(const Eigen::AlignedBox3d& box) {
  double bounds[6] = {box.min().x(), box.max().x(), box.min().y(), box.max().y(), box.min().z(), box.max().z()};
  static_cast<vtkBoxRepresentation*>(widget_->GetRepresentation())->PlaceWidget(bounds);
}

Eigen::AlignedBox3d PassThroughBox::box() const {
  vtkNew<vtkPolyData> corners;
  static_cast<vtkBoxRepresentation*>(widget_->GetRepresentation())->GetPolyData(corners);
  double b[6];
  corners->GetBounds(b);
  return Eigen::AlignedBox3d(Eigen::Vector3d(b[0], b[2], b[4]), Eigen::Vector3d(b[1], b[3], b[5]));
}

void PassThroughBox::setVisible(bool visible) {
  visible_ = visible;
  if (visible)
    widget_->On();
  else
    widget_->Off();
}

}  // namespace seamline::app
