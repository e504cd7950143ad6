#pragma once
// Spheres drawn at points: line ends, corners, edit handles, a path's start.
// One glyph filter over a sphere source; not pickable, so that a click at a
// sphere reaches the cloud or the line under it.
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <array>
#include <vector>

class vtkActor;

namespace seamline::app {

struct SphereGlyphStyle {
  double radius = 0.002;               // m
  std::array<double, 3> rgb{1, 1, 1};  // 0..1
  double ambient = 0.3;                // VTK lighting coefficients
  double diffuse = 1.0;
  int theta_resolution = 14;  // the sphere's facets around and along
  int phi_resolution = 10;
};

vtkSmartPointer<vtkActor> sphereGlyphActor(const std::vector<Eigen::Vector3d>& centres, const SphereGlyphStyle& style);

}  // namespace seamline::app
