#pragma once
// How big a point is drawn: a fixed size the operator chose, or one from the
// cloud's measured spacing and the zoom, so that a sparse scan (LiDAR rows
// several millimetres apart) shows surfaces instead of dust while a dense
// capture keeps its fine points.
#include <cstdint>
#include <vector>

#include "core/types.h"

class vtkRenderer;

namespace seamline::app {

struct PointSizeRule {
  double min_px = 2;   // a dense cloud's points: no bigger than the fixed default
  double max_px = 8;   // beyond this a point hides the seams it should show
  double cover = 1.0;  // of the on-screen spacing: the points touch, the surface closes
};

// The spacing of the points `drawn` (indices into `cloud`) as surfaces see it,
// m: the side of the area each point stands for, from how many fall in the
// cells of a grid they occupy (the median over cells, on a seeded sample of at
// most 100 000, cells grown until they hold several points). A line scanner's
// rows 14 mm apart with points 1.4 mm apart along them give about 4.5 mm; a
// Kinect capture at 0.75 m about 1.4 mm. 0 for fewer than 10 points.
double arealSpacing(const PointCloud& cloud, const std::vector<std::uint32_t>& drawn);

// The size, px, for points `spacing_m` apart seen at `metres_per_pixel`
// (whole pixels, so a still view draws the same picture at every frame).
double pointSizeFor(double spacing_m, double metres_per_pixel, const PointSizeRule& rule = {});

// Metres per (device) pixel at the camera's focal point, from its view angle
// or parallel scale and the renderer's height; 0 when the renderer has no size.
double metresPerPixel(vtkRenderer* renderer);

}  // namespace seamline::app
