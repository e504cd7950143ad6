#pragma once
// The benchmarks' scene, one for all of them so that their ratios are of the same
// clouds: the simulator's T joint on a table filling the frame, Kinect model, seed 7.
#include <cstdio>

#include "sim/simulator.h"

namespace seamline::bench {

// Simulated at width x height; prints the scene's line that heads each benchmark's output.
inline sim::SimOutput benchScene(int width, int height) {
  SimParams sp;
  sp.width = width;
  sp.height = height;
  sp.seed = 7;
  sim::SimOutput out = sim::simulate("tjoint", sp);
  std::printf("T joint %dx%d (%zu points, Kinect model, %.2f m):\n", width, height, out.cloud.size(), sp.distance);
  return out;
}

}  // namespace seamline::bench
