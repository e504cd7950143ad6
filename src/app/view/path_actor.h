#pragma once
// The path seams in the view (colour paths, curved edge seams): a tube along each path, its start marked,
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

  // `radius` of the tube in metres; a glyph pair every `every` samples (and at
  // both ends); the paths of `selected` (ids) in white, dropped ones in grey.
  void setPaths(const std::vector<OrientedPath>& paths, double radius, int every = 10,
                const std::vector<int>& selected = {});
  void setVisible(bool visible);
  // How many glyph pairs are drawn (for the tests).
  int glyphCount() const { return glyphs_; }

 private:
  void removeAll();
  void addActors();
  vtkSmartPointer<vtkActor> tube(const std::vector<const OrientedPath*>& paths, double radius, const double* rgb) const;
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  bool visible_ = true;
  int glyphs_ = 0;
};

}  // namespace seamline::app
