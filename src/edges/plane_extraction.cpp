#include "edges/plane_extraction.h"

#include "core/grid_key.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace seamline::edges {

namespace {

// Voxels grouped by a coarse cell of the sampling radius, so the three points of
// a hypothesis come from one neighbourhood (far more often on one surface).
// The order is sorted once; each round only drops the voxels already used.
struct CoarseCells {
  std::vector<std::uint32_t> order;        // pooled voxel indices, grouped by coarse cell
  std::vector<std::uint32_t> begin, end;   // per position in `order`: its cell's range
};

std::vector<std::pair<std::uint64_t, std::uint32_t>> sortByCoarseCell(const VoxelGrid& grid, double radius) {
  const std::size_t M = grid.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(M);
  if (M == 0) return keyed;
  std::vector<std::uint64_t> keys(M);
  for (std::uint32_t v = 0; v < M; ++v) keys[v] = cellKey(grid.centroid(v) - grid.reference(), radius);
  // The key packs (x, y, z) cell numbers, x highest, so key order is the order
  // of a dense index over the occupied box. When that box is not much larger
  // than the voxel count, a counting sort (stable: voxel order within a cell)
  // gives exactly what sorting the (key, voxel) pairs gives, in linear time.
  std::array<std::uint64_t, 3> lo{~0ull, ~0ull, ~0ull}, hi{0, 0, 0};
  for (const std::uint64_t k : keys)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], cellKeyField(k, a));
      hi[a] = std::max(hi[a], cellKeyField(k, a));
    }
  const std::uint64_t ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
  const std::uint64_t box = (hi[0] - lo[0] + 1) * ny * nz;  // at most 2^63
  if (box > 4 * M + (1 << 16)) {
    for (std::uint32_t v = 0; v < M; ++v) keyed[v] = {keys[v], v};
    std::sort(keyed.begin(), keyed.end());
    return keyed;
  }
  const auto dense = [&](std::uint64_t k) {
    return ((cellKeyField(k, 0) - lo[0]) * ny + (cellKeyField(k, 1) - lo[1])) * nz + (cellKeyField(k, 2) - lo[2]);
  };
  std::vector<std::uint32_t> start(box + 1, 0);
  for (const std::uint64_t k : keys) ++start[dense(k) + 1];
  for (std::size_t i = 1; i <= box; ++i) start[i] += start[i - 1];
  for (std::uint32_t v = 0; v < M; ++v) keyed[start[dense(keys[v])]++] = {keys[v], v};
  return keyed;
}

CoarseCells groupByCell(const std::vector<std::pair<std::uint64_t, std::uint32_t>>& sorted,
                        const std::vector<std::uint8_t>& used) {
  CoarseCells cells;
  std::vector<std::uint64_t> keys;
  for (const auto& [key, v] : sorted) {
    if (used[v]) continue;
    cells.order.push_back(v);
    keys.push_back(key);
  }
  const std::size_t n = keys.size();
  cells.begin.resize(n);
  cells.end.resize(n);
  std::size_t start = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    if (i == n || keys[i] != keys[start]) {
      for (std::size_t k = start; k < i; ++k) {
        cells.begin[k] = static_cast<std::uint32_t>(start);
        cells.end[k] = static_cast<std::uint32_t>(i);
      }
      start = i;
    }
  }
  return cells;
}

}  // namespace

double voxelArea(std::size_t voxels, double voxel_size, const Eigen::Vector3d& normal) {
  // A plane crosses about (|nx| + |ny| + |nz|) voxels per voxel face of its area.
  const double crossing = std::abs(normal.x()) + std::abs(normal.y()) + std::abs(normal.z());
  return double(voxels) * voxel_size * voxel_size / std::max(1.0, crossing);
}

PlaneFit refitFromVoxels(const VoxelGrid& grid, const std::vector<std::uint32_t>& voxels) {
  // Count-weighted voxel centroids: the scatter inside a voxel barely changes a
  // plane's normal, and the final fit is redone from the points anyway.
  Moments m;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    if (i + 16 < voxels.size()) grid.prefetch(voxels[i + 16]);
    const std::uint32_t v = voxels[i];
    const double w = grid.count(v);
    const Eigen::Vector3d c = grid.centroid(v) - grid.reference();
    m.n += w;
    m.sum += w * c;
    m.outer += w * c * c.transpose();
  }
  return fitPlane(m, grid.reference());
}

std::vector<Plane> extractPlanes(const VoxelGrid& grid, const PlaneParams& p, const OutlierParams& o,
                                 Progress* progress) {
  std::vector<Plane> planes;
  const std::size_t M = grid.size();
  if (M < 3) return planes;
  std::mt19937_64 rng(p.seed);
  std::vector<std::uint8_t> used(M, 0);
  std::vector<std::uint32_t> pool(M);
  for (std::uint32_t v = 0; v < M; ++v) pool[v] = v;
  const std::size_t minPool = std::max<std::size_t>(3, static_cast<std::size_t>(p.min_remaining_fraction * M));
  const double thr = p.distance_threshold;
  // Like PCL's normal-plane model: an inlier must also face the plane's way, so a
  // narrow face (a bevel) is not swallowed by a big plane it crosses.
  const std::vector<Eigen::Vector3f>& normals = grid.neighbourhoodNormals();
  const float cosTol = static_cast<float>(std::cos(p.normal_tolerance_deg * M_PI / 180.0));
  // A voxel without a clear normal is an edge, a flying pixel, or noise thicker
  // than its neighbourhood. When most voxels have one (a clean sensor), the
  // unclear ones stay out; when most do not (thick noise), distance alone decides.
  std::size_t flat = 0;
  for (const auto& n : normals) flat += !n.isZero();
  const bool unclearPasses = flat < M / 2;
  auto agrees = [&](std::uint32_t v, const Eigen::Vector3f& n) {
    if (p.normal_tolerance_deg >= 90.0) return true;
    if (normals[v].isZero()) return unclearPasses;
    return std::abs(normals[v].dot(n)) >= cosTol;
  };

  const auto coarse = sortByCoarseCell(grid, p.sample_radius);
  std::vector<std::uint32_t> stamp(M, 0);
  std::uint32_t round = 0;
  std::vector<std::uint32_t> inliers, queue, sample;
  std::vector<float> sx, sy, sz, snx, sny, snz, sfree;
  int failures = 0;
  const int maxFailures = 5;

  // The pool must still be able to hold a plane of min_area (in the best case, a plane across voxel faces).
  const std::size_t minVoxels = static_cast<std::size_t>(p.min_area / (grid.voxelSize() * grid.voxelSize()));
  while (static_cast<int>(planes.size()) < p.max_planes && pool.size() >= std::max(minPool, minVoxels) &&
         failures < maxFailures) {
    checkCancelled(progress);
    const CoarseCells cells = groupByCell(coarse, used);
    const std::size_t S = std::min<std::size_t>(static_cast<std::size_t>(p.score_samples), pool.size());
    sample.resize(S);
    std::uniform_int_distribution<std::size_t> anyPos(0, pool.size() - 1);
    for (auto& s : sample) s = pool[anyPos(rng)];
    // The sample gathered once into plain float arrays, relative to the grid's
    // reference: each hypothesis then scores it in one vectorisable pass instead
    // of chasing 4000 voxels through the grid.
    sx.resize(S), sy.resize(S), sz.resize(S), snx.resize(S), sny.resize(S), snz.resize(S), sfree.resize(S);
    for (std::size_t i = 0; i < S; ++i) {
      const Eigen::Vector3d c = grid.centroid(sample[i]) - grid.reference();
      const Eigen::Vector3f& n = normals[sample[i]];
      sx[i] = float(c.x()), sy[i] = float(c.y()), sz[i] = float(c.z());
      snx[i] = n.x(), sny[i] = n.y(), snz[i] = n.z();
      // An unclear normal passes or fails the normal test whatever the hypothesis.
      sfree[i] = p.normal_tolerance_deg >= 90.0 || (n.isZero() && unclearPasses) ? 1.0f : 0.0f;
    }

    // Hypotheses are drawn in one seeded sequence, then scored on all cores.
    std::vector<PlaneModel> hyps;
    std::vector<std::uint32_t> seeds;
    hyps.reserve(static_cast<std::size_t>(p.hypotheses));
    for (int h = 0; h < p.hypotheses; ++h) {
      const std::size_t pos = anyPos(rng);
      const std::uint32_t b = cells.begin[pos], e = cells.end[pos];
      if (e - b < 3) continue;
      std::uniform_int_distribution<std::uint32_t> inCell(b, e - 1);
      const std::uint32_t i1 = inCell(rng), i2 = inCell(rng);
      if (i1 == pos || i2 == pos || i1 == i2) continue;
      PlaneModel m;
      if (!planeThrough(grid.centroid(cells.order[pos]), grid.centroid(cells.order[i1]),
                        grid.centroid(cells.order[i2]), m))
        continue;
      hyps.push_back(m);
      seeds.push_back(cells.order[pos]);
    }
    std::vector<std::size_t> scores(hyps.size(), 0);
    const float thrf = static_cast<float>(thr);
#pragma omp parallel for schedule(static)
    for (std::int64_t h = 0; h < static_cast<std::int64_t>(hyps.size()); ++h) {
      const Eigen::Vector3f nf = hyps[h].normal.cast<float>();
      const float a = nf.x(), b = nf.y(), c = nf.z();
      const float d = static_cast<float>(hyps[h].signedDistance(grid.reference()));
      // Branch-free, so that the compiler vectorises it.
      std::uint32_t score = 0;
      const float* x = sx.data();
      const float* y = sy.data();
      const float* z = sz.data();
      const float* nx = snx.data();
      const float* ny = sny.data();
      const float* nz = snz.data();
      const float* fr = sfree.data();
      for (std::size_t i = 0; i < S; ++i) {
        const float dist = std::fabs(a * x[i] + b * y[i] + c * z[i] + d);
        const float facing = std::fabs(a * nx[i] + b * ny[i] + c * nz[i]) + fr[i];  // sfree is 0 or 1 (>= cosTol)
        score += static_cast<std::uint32_t>(dist < thrf) & static_cast<std::uint32_t>(facing >= cosTol);
      }
      scores[h] = score;
    }
    PlaneModel best;
    std::size_t bestScore = 0;
    std::uint32_t bestSeed = 0;
    for (std::size_t h = 0; h < hyps.size(); ++h)
      if (scores[h] > bestScore) {
        bestScore = scores[h];
        best = hyps[h];
        bestSeed = seeds[h];
      }
    if (bestScore < 3) break;

    // Least-squares refinement on the connected patch of inliers around the
    // hypothesis' seed, within half the threshold. A noisy 3-point hypothesis is
    // tilted by about a degree; refit on all its inliers it can settle between two
    // parallel surfaces (a plate on a table) and take both. The last pass counts
    // every inlier at the full threshold.
    PlaneModel model = best;
    double rms = 0;
    for (int it = 0; it <= p.refine_iterations; ++it) {
      inliers.clear();
      const bool last = it == p.refine_iterations;
      const double within = last ? thr : 0.5 * thr;
      const Eigen::Vector3f nf = model.normal.cast<float>();
      for (std::uint32_t v : pool)
        if (std::abs(model.signedDistance(grid.centroid(v))) < within && agrees(v, nf)) inliers.push_back(v);
      if (last || inliers.size() < 3) break;
      ++round;
      for (std::uint32_t v : inliers) stamp[v] = round;
      queue.clear();
      if (stamp[bestSeed] == round) {
        stamp[bestSeed] = round - 1;
        queue.push_back(bestSeed);
      }
      // The queue runs in search order, its neighbour lists far apart in memory:
      // each is asked for a few voxels ahead.
      for (std::size_t q = 0; q < queue.size(); ++q) {
        if (q + 8 < queue.size()) __builtin_prefetch(grid.neighboursBegin(queue[q + 8]));
        for (auto nb = grid.neighboursBegin(queue[q]); nb != grid.neighboursEnd(queue[q]); ++nb)
          if (stamp[*nb] == round) {
            stamp[*nb] = round - 1;
            queue.push_back(*nb);
          }
      }
      ++round;
      // Noise thicker than half the threshold breaks the patch apart: then the
      // surface is not coherent at that scale and all inliers are used.
      const bool coherent = queue.size() >= 3 && queue.size() * 5 >= inliers.size();
      const PlaneFit fit = refitFromVoxels(grid, coherent ? queue : inliers);
      if (!fit.ok) break;
      model = fit.plane;
      rms = fit.rms;
    }

    // Outlier removal by connectivity: keep the inlier components that are large enough.
    ++round;
    for (std::uint32_t v : inliers) stamp[v] = round;
    std::vector<std::uint32_t> kept, rejected;
    const double voxelA = voxelArea(1, grid.voxelSize(), model.normal);
    for (std::uint32_t seed : inliers) {
      if (stamp[seed] != round) continue;
      stamp[seed] = round - 1;  // visited (any value other than `round`)
      queue.assign(1, seed);
      for (std::size_t q = 0; q < queue.size(); ++q) {
        if (q + 8 < queue.size()) __builtin_prefetch(grid.neighboursBegin(queue[q + 8]));
        for (auto it = grid.neighboursBegin(queue[q]); it != grid.neighboursEnd(queue[q]); ++it)
          if (const std::uint32_t n = *it; stamp[n] == round) {
            stamp[n] = round - 1;
            queue.push_back(n);
          }
      }
      const bool big = !o.enabled || double(queue.size()) * voxelA >= o.min_component_area;
      auto& dst = big ? kept : rejected;
      dst.insert(dst.end(), queue.begin(), queue.end());
    }
    ++round;  // keep stamps of this round distinct from the next

    const double area = voxelArea(kept.size(), grid.voxelSize(), model.normal);
    if (area < p.min_area || kept.size() < 3) {
      // Too small: these voxels cannot form a plane; drop them from the search.
      ++failures;
      for (std::uint32_t v : inliers) used[v] = 1;
    } else {
      failures = 0;
      const PlaneFit fit = refitFromVoxels(grid, kept);
      Plane plane;
      plane.model = fit.ok ? fit.plane : model;
      plane.rms = fit.ok ? fit.rms : rms;
      plane.voxels = std::move(kept);
      plane.area = area;
      for (std::uint32_t v : plane.voxels) used[v] = 1;
      planes.push_back(std::move(plane));
    }
    pool.erase(std::remove_if(pool.begin(), pool.end(), [&](std::uint32_t v) { return used[v] != 0; }), pool.end());
    reportProgress(progress, 1.0 - double(pool.size()) / double(M), "planes");
  }
  return planes;
}

}  // namespace seamline::edges
