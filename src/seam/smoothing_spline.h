#pragma once
// A parametric smoothing spline through ordered 3D points: a cubic B-spline of
// the arc length with uniform knots and a second-difference penalty (a P-spline,
// Eilers & Marx 1996), solved with Eigen's LDLT. The penalty is chosen by
// generalised cross-validation unless given.
#include <Eigen/Core>

#include <vector>

namespace seamline::seam {

struct SmoothingSpline {
  double t0 = 0, t1 = 1;  // parameter range (arc length, m)
  double knot_step = 0.01;
  std::vector<Eigen::Vector3d> control;  // B-spline coefficients
  double smoothing = 0;                  // the penalty weight used
  double residual_rms = 0;               // m, data to curve
  bool chosen_by_gcv = false;

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d derivative(double t) const;
};

// Throws Error with fewer than 8 points or a zero-length parameter range.
SmoothingSpline fitSmoothingSpline(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& points,
                                   double knot_spacing, double smoothing);

}  // namespace seamline::seam
