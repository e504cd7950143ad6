#include "edges/passthrough.h"

#include <omp.h>

#include <utility>

#include "core/errors.h"

namespace seamline::edges {

CompactIndices passThrough(const PointCloud& cloud, const PassThroughParams& p, const Eigen::Vector3d& viewpoint,
                           const Progress* progress) {
  const Eigen::Vector3f vp = viewpoint.cast<float>();
  const double maxRange2 = p.max_range * p.max_range;
  const bool rangeLimited = std::isfinite(p.max_range);
  auto keeps = [&](const Eigen::Vector3f& q) {
    if (!p.enabled) return true;
    if (!p.x.contains(q.x()) || !p.y.contains(q.y()) || !p.z.contains(q.z())) return false;
    return !rangeLimited || (q - vp).squaredNorm() <= maxRange2;
  };
  // Two passes over blocks of points on all cores: count what each block
  // keeps, then write each block's kept indices where the counts put them (the
  // list ascends as a serial pass gives it, with no per-point flags stored).
  constexpr std::size_t kBlock = 1 << 16;
  const std::size_t n = cloud.size();
  const std::int64_t blocks = static_cast<std::int64_t>((n + kBlock - 1) / kBlock);
  std::vector<std::size_t> kept(static_cast<std::size_t>(blocks) + 1, 0), finite(static_cast<std::size_t>(blocks), 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    if (progress && progress->isCancelled()) continue;  // thrown below
    const std::size_t end = std::min(n, std::size_t(b + 1) * kBlock);
    // Counted in registers, stored once: the blocks' counts share cache lines.
    std::size_t finiteHere = 0, keptHere = 0;
    for (std::size_t i = std::size_t(b) * kBlock; i < end; ++i) {
      const Eigen::Vector3f& q = cloud.points[i];
      if (!isFinite(q)) continue;
      ++finiteHere;
      keptHere += keeps(q);
    }
    finite[b] = finiteHere;
    kept[b + 1] = keptHere;
  }
  checkCancelled(progress);
  std::size_t finiteCount = 0;
  for (std::int64_t b = 0; b < blocks; ++b) {
    kept[b + 1] += kept[b];
    finiteCount += finite[b];
  }
  if (finiteCount == 0) throw Error("the cloud has no valid points (all coordinates are NaN or infinite)");
  if (kept.back() == 0)
    throw Error("the pass-through filter removed all " + std::to_string(finiteCount) +
                " valid points; check passthrough.x, .y, .z and .max_range");
  std::vector<std::uint32_t> values(kept.back());
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    std::uint32_t* out = values.data() + kept[b];
    const std::size_t end = std::min(n, std::size_t(b + 1) * kBlock);
    for (std::size_t i = std::size_t(b) * kBlock; i < end; ++i)
      if (isFinite(cloud.points[i]) && keeps(cloud.points[i])) *out++ = static_cast<std::uint32_t>(i);
  }
  return CompactIndices::fromValues(std::move(values));
}

}  // namespace seamline::edges
