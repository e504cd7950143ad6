#pragma once
// The colour-seam paths in the view: a tube along each path, its start marked,
// and every N samples the frame the torch will use: the tangent (travel, green
// arrow) and the surface normal (cyan arrow).
#include <vtkSmartPointer.h>

#include <vector>

#include "edit/path_ops.h"

class vtkActor;
class vtkRenderer;

namespace seamline::app {

class PathActor {
 public:
  explicit PathActor(vtkRenderer* renderer);
  ~PathActor();

  // `radius` of the tube in metres; a glyph pair every `every` samples (and at both ends).
  void setPaths(const std::vector<OrientedPath>& paths, double radius, int every = 10);
  void setVisible(bool visible);
  // How many glyph pairs are drawn (for the tests).
  int glyphCount() const { return glyphs_; }

 private:
  void removeAll();
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  bool visible_ = true;
  int glyphs_ = 0;
};

}  // namespace seamline::app
