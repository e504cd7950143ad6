#include "edges/passthrough.h"

#include "core/errors.h"

namespace seamline::edges {

CompactIndices passThrough(const PointCloud& cloud, const PassThroughParams& p, const Eigen::Vector3d& viewpoint,
                           const Progress* progress) {
  CompactIndices out;
  out.reserve(cloud.size());
  std::size_t finite = 0;
  const Eigen::Vector3f vp = viewpoint.cast<float>();
  const double maxRange2 = p.max_range * p.max_range;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if ((i & 0xfffff) == 0) checkCancelled(progress);  // every million points
    const Eigen::Vector3f& q = cloud.points[i];
    if (!isFinite(q)) continue;
    ++finite;
    if (p.enabled) {
      if (!p.x.contains(q.x()) || !p.y.contains(q.y()) || !p.z.contains(q.z())) continue;
      if (std::isfinite(p.max_range) && (q - vp).squaredNorm() > maxRange2) continue;
    }
    out.push_back(static_cast<std::uint32_t>(i));
  }
  out.shrinkUnused();  // reserved for every point; a box may keep few
  if (finite == 0) throw Error("the cloud has no valid points (all coordinates are NaN or infinite)");
  if (out.empty())
    throw Error("the pass-through filter removed all " + std::to_string(finite) +
                " valid points; check passthrough.x, .y, .z and .max_range");
  return out;
}

}  // namespace seamline::edges
