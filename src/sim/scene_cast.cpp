#include "sim/scene_cast.h"

namespace seamline::sim {

bool castRay(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, SceneHit& out) {
  bool any = false;
  RayHit h;
  auto take = [&](const Rgb& albedo, bool metal) {
    if (any && h.t >= out.hit.t) return;
    out.hit = h;
    out.albedo = albedo;
    out.metal = metal;
    any = true;
  };
  const double tMin = 1e-9;
  for (std::size_t i = 0; i < scene.solids.size(); ++i)
    if (intersect(scene.solids[i], origin, dir, tMin, h))
      take(scene.solids[i].albedo, static_cast<int>(i) != scene.table_solid);
  for (const auto& c : scene.cylinders)
    if (intersect(c, origin, dir, tMin, h)) take(c.albedo, true);
  for (const auto& c : scene.capsules)
    if (intersect(c, origin, dir, tMin, h)) take(c.albedo, true);
  for (const auto& c : scene.carved)
    if (intersect(c, origin, dir, tMin, h)) take(c.solid.albedo, true);
  return any;
}

}  // namespace seamline::sim
