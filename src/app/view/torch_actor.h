#pragma once
// The torch along one seam in the 3D view: the tool centre points joined
// (approach, the weld, retreat), the torch axis at every pose (red where the
// clearance check flagged the pose), and the torch itself (nozzle and body, the
// config's torch: section) at the pose the Poses panel's slider chose, red
// when that pose is flagged. Not pickable: a click reaches the seam under it.
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include "core/config.h"

class vtkActor;
class vtkRenderer;

namespace seamline::app {

struct SeamTorch;

class TorchActor {
 public:
  explicit TorchActor(vtkRenderer* renderer);
  ~TorchActor();
  TorchActor(const TorchActor&) = delete;
  TorchActor& operator=(const TorchActor&) = delete;

  // `seam` null or without poses: nothing drawn. `pose` indexes seam->poses.
  void show(const SeamTorch* seam, int pose, const TorchParams& torch);
  void setVisible(bool visible);

  // What is drawn (for the tests): the torch's placement (tool frame to the
  // view's), whether it is drawn red, and how many axes are red.
  bool torchShown() const;
  Eigen::Matrix4d torchPlacement() const;
  bool torchFlagged() const { return torch_flagged_; }
  int flaggedAxes() const { return flagged_axes_; }

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> path_, axes_, torch_;
  bool visible_ = true, torch_flagged_ = false;
  int flagged_axes_ = 0;
};

}  // namespace seamline::app
