#pragma once
// One ray against everything a scene holds (the union of its pieces: the
// nearest entry point of any of them is the surface).
#include <Eigen/Core>

#include "sim/scenes.h"

namespace seamline::sim {

struct SceneHit {
  RayHit hit;
  Rgb albedo;
  bool metal = true;  // a part (bright steel), not the table
};

bool castRay(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, SceneHit& out);

}  // namespace seamline::sim
