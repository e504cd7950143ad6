#pragma once
// The pass-through limits as a translucent box in the view (VTK's box widget):
// drag its faces to change them, or set them by number. It only shows and
// reports the box; the view greys the points outside, the workbench applies it.
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>

#include <functional>

class vtkBoxWidget2;
class vtkCallbackCommand;
class vtkRenderWindowInteractor;
class vtkRenderer;

namespace seamline::app {

class PassThroughBox {
 public:
  // `renderer`: the one it is drawn in and takes the mouse in (the scene's).
  PassThroughBox(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  ~PassThroughBox();

  void setBox(const Eigen::AlignedBox3d& box);
  Eigen::AlignedBox3d box() const;
  void setVisible(bool visible);
  bool visible() const { return visible_; }
  // Called while the operator drags a face (and when the drag ends).
  std::function<void(const Eigen::AlignedBox3d&)> onChanged;

 private:
  vtkSmartPointer<vtkBoxWidget2> widget_;
  vtkSmartPointer<vtkCallbackCommand> callback_;
  bool visible_ = false;
};

}  // namespace seamline::app
