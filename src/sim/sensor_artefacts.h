#pragma once
// What real depth sensors do beyond Gaussian noise (docs/simulator.md, with the
// sources of the numbers). Each is a switch of SimParams, off by default.
#include <vector>

#include "core/config.h"

namespace seamline::sim {

// Kinect v1: depth comes from a disparity measured in 1/8 pixel by a camera of
// 580 px focal length 75 mm from the projector (Khoshelham and Oude Elberink
// 2012): z is rounded to the nearest such step, 2.9e-3 z^2 m (1.4 mm at 0.7 m).
double kinectDisparityStep(double z);
double quantiseKinectDepth(double z);

// Block matching: every pixel's depth is the mean disparity (1 / z) of the
// valid pixels in the `window` x `window` around it. On a plane 1 / z is affine
// in the pixel coordinates, so planes keep their depth; depth edges become ramps
// over the window and creases are rounded. NaN pixels stay NaN. O(pixels).
void smearDepthByWindow(std::vector<double>& depth, int width, int height, int window);

// The chance that a return is lost: bright metal (`metal`) seen within
// specular_cone_deg of its normal (the projector's mirror direction, next to the
// camera) loses specular_dropout of them; from grazing_holes_deg of incidence
// the share lost grows linearly to all at 81 deg (active stereo finds no match
// on the stretched pattern). 0 when both switches are off.
double dropoutChance(const SimParams& params, double cos_incidence, bool metal);

}  // namespace seamline::sim
