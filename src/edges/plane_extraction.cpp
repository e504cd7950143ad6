#include "edges/plane_extraction.h"

#include "core/grid_key.h"
#include "edges/plane_steps.h"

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
  std::vector<std::uint32_t> order;       // pooled voxel indices, grouped by coarse cell
  std::vector<std::uint32_t> begin, end;  // per position in `order`: its cell's range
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

namespace {

// The search of extractPlanes, one round (one plane) at a time. Its state is
// what the rounds share: the pool, the stamps of the connectivity searches and
// the one random sequence (so a seed repeats exactly).
class PlaneSearch {
 public:
  PlaneSearch(const VoxelGrid& grid, const PlaneParams& p, const OutlierParams& o, const ViewSensors* sensors)
      : grid_(grid),
        p_(p),
        o_(o),
        rng_(p.seed),
        used_(grid.size(), 0),
        pool_(grid.size()),
        stamp_(grid.size(), 0),
        normals_(grid.neighbourhoodNormals()),
        cosTol_(static_cast<float>(std::cos(p.normal_tolerance_deg * M_PI / 180.0))),
        coarse_(sortByCoarseCell(grid, p.sample_radius)) {
    for (std::uint32_t v = 0; v < grid.size(); ++v) pool_[v] = v;
    // A voxel without a clear normal is an edge, a flying pixel, or noise thicker
    // than its neighbourhood. When most voxels have one (a clean sensor), the
    // unclear ones stay out; when most do not (thick noise), distance alone decides.
    std::size_t flat = 0;
    for (const auto& n : normals_) flat += !n.isZero();
    unclearPasses_ = flat < grid.size() / 2;
    // Captures with their own voxels: a surface is seen from its free side, so a
    // plane takes only voxels whose sensor lies on one side of it.
    if (sensors && grid.splitByView()) sensors_ = sensors;
  }

  std::vector<Plane> run(Progress* progress);

 private:
  // Which side of `m` the voxel's sensor is on: +1, -1, 0 on it (or one sensor for all).
  int sideOf(std::uint32_t v, const PlaneModel& m) const {
    if (!sensors_) return 1;
    const double s = m.signedDistance((*sensors_)[grid_.view(v)]);
    return s > p_.distance_threshold ? 1 : (s < -p_.distance_threshold ? -1 : 0);
  }
  bool agrees(std::uint32_t v, const Eigen::Vector3f& n) const {
    if (p_.normal_tolerance_deg >= 90.0) return true;
    if (normals_[v].isZero()) return unclearPasses_;
    return std::abs(normals_[v].dot(n)) >= cosTol_;
  }
  void gatherSample(std::size_t S);
  void drawHypotheses(const CoarseCells& cells);
  void scoreHypotheses();
  // The best hypothesis refit on its connected patch; `inliers_` gets the last
  // pass's inliers at the full threshold. False when nothing was inlier.
  PlaneModel refine(const PlaneModel& best, std::uint32_t seed, int side, double& rms);
  // The paper's outlier removal as connectivity: the large enough components of `inliers_`.
  std::vector<std::uint32_t> keepComponents(const PlaneModel& model);
  // A plane across a step (plane_steps.h) keeps the larger side; the other
  // stays in the pool, for a plane of its own.
  void dropTheStepsOtherSide(const PlaneModel& model, std::vector<std::uint32_t>& kept);

  const VoxelGrid& grid_;
  const PlaneParams& p_;
  const OutlierParams& o_;
  const ViewSensors* sensors_ = nullptr;
  std::mt19937_64 rng_;
  std::vector<std::uint8_t> used_;
  std::vector<std::uint32_t> pool_, stamp_, inliers_, queue_, sample_, seeds_;
  std::uint32_t round_ = 0;
  const std::vector<Eigen::Vector3f>& normals_;
  const float cosTol_;
  bool unclearPasses_ = false;
  const std::vector<std::pair<std::uint64_t, std::uint32_t>> coarse_;
  std::vector<float> sx_, sy_, sz_, snx_, sny_, snz_, sfree_;
  std::vector<std::uint32_t> sview_;
  std::vector<PlaneModel> hyps_;
  std::vector<std::size_t> scores_;
  std::vector<int> sides_;  // per hypothesis: the side of its sensors its inliers are seen from
};

void PlaneSearch::gatherSample(std::size_t S) {
  sample_.resize(S);
  std::uniform_int_distribution<std::size_t> anyPos(0, pool_.size() - 1);
  for (auto& s : sample_) s = pool_[anyPos(rng_)];
  // The sample gathered once into plain float arrays, relative to the grid's
  // reference: each hypothesis then scores it in one vectorisable pass instead
  // of chasing 4000 voxels through the grid.
  sx_.resize(S), sy_.resize(S), sz_.resize(S), snx_.resize(S), sny_.resize(S), snz_.resize(S), sfree_.resize(S);
  sview_.resize(sensors_ ? S : 0);
  for (std::size_t i = 0; i < S; ++i) {
    const Eigen::Vector3d c = grid_.centroid(sample_[i]) - grid_.reference();
    const Eigen::Vector3f& n = normals_[sample_[i]];
    sx_[i] = float(c.x()), sy_[i] = float(c.y()), sz_[i] = float(c.z());
    snx_[i] = n.x(), sny_[i] = n.y(), snz_[i] = n.z();
    // An unclear normal passes or fails the normal test whatever the hypothesis.
    sfree_[i] = p_.normal_tolerance_deg >= 90.0 || (n.isZero() && unclearPasses_) ? 1.0f : 0.0f;
    if (sensors_) sview_[i] = grid_.view(sample_[i]);
  }
}

void PlaneSearch::drawHypotheses(const CoarseCells& cells) {
  // Hypotheses are drawn in one seeded sequence, then scored on all cores.
  std::uniform_int_distribution<std::size_t> anyPos(0, pool_.size() - 1);
  hyps_.clear();
  seeds_.clear();
  hyps_.reserve(static_cast<std::size_t>(p_.hypotheses));
  for (int h = 0; h < p_.hypotheses; ++h) {
    const std::size_t pos = anyPos(rng_);
    const std::uint32_t b = cells.begin[pos], e = cells.end[pos];
    if (e - b < 3) continue;
    std::uniform_int_distribution<std::uint32_t> inCell(b, e - 1);
    const std::uint32_t i1 = inCell(rng_), i2 = inCell(rng_);
    if (i1 == pos || i2 == pos || i1 == i2) continue;
    PlaneModel m;
    if (!planeThrough(grid_.centroid(cells.order[pos]), grid_.centroid(cells.order[i1]),
                      grid_.centroid(cells.order[i2]), m))
      continue;
    hyps_.push_back(m);
    seeds_.push_back(cells.order[pos]);
  }
}

void PlaneSearch::scoreHypotheses() {
  const std::size_t S = sample_.size();
  scores_.assign(hyps_.size(), 0);
  sides_.assign(hyps_.size(), 1);
  const float thrf = static_cast<float>(p_.distance_threshold);
  const float cosTol = cosTol_;
#pragma omp parallel for schedule(static)
  for (std::int64_t h = 0; h < static_cast<std::int64_t>(hyps_.size()); ++h) {
    const Eigen::Vector3f nf = hyps_[h].normal.cast<float>();
    const float a = nf.x(), b = nf.y(), c = nf.z();
    const float d = static_cast<float>(hyps_[h].signedDistance(grid_.reference()));
    const float* x = sx_.data();
    const float* y = sy_.data();
    const float* z = sz_.data();
    const float* nx = snx_.data();
    const float* ny = sny_.data();
    const float* nz = snz_.data();
    const float* fr = sfree_.data();
    if (!sensors_) {
      // Branch-free, so that the compiler vectorises it.
      std::uint32_t score = 0;
      for (std::size_t i = 0; i < S; ++i) {
        const float dist = std::fabs(a * x[i] + b * y[i] + c * z[i] + d);
        const float facing = std::fabs(a * nx[i] + b * ny[i] + c * nz[i]) + fr[i];  // sfree is 0 or 1 (>= cosTol)
        score += static_cast<std::uint32_t>(dist < thrf) & static_cast<std::uint32_t>(facing >= cosTol);
      }
      scores_[h] = score;
      continue;
    }
    // Captures: the inliers seen from the plane's one side or the other; the larger count wins.
    std::vector<int> side(sensors_->size());
    for (std::size_t w = 0; w < side.size(); ++w) {
      const double sd = hyps_[h].signedDistance((*sensors_)[w]);
      side[w] = sd > p_.distance_threshold ? 1 : (sd < -p_.distance_threshold ? -1 : 0);
    }
    std::uint32_t front = 0, back = 0;
    for (std::size_t i = 0; i < S; ++i) {
      const float dist = std::fabs(a * x[i] + b * y[i] + c * z[i] + d);
      const float facing = std::fabs(a * nx[i] + b * ny[i] + c * nz[i]) + fr[i];
      if (!(dist < thrf && facing >= cosTol)) continue;
      front += side[sview_[i]] > 0;
      back += side[sview_[i]] < 0;
    }
    scores_[h] = std::max(front, back);
    sides_[h] = back > front ? -1 : 1;
  }
}

PlaneModel PlaneSearch::refine(const PlaneModel& best, std::uint32_t seed, int side, double& rms) {
  // Least-squares refinement on the connected patch of inliers around the
  // hypothesis' seed, within half the threshold. A noisy 3-point hypothesis is
  // tilted by about a degree; refit on all its inliers it can settle between two
  // parallel surfaces (a plate on a table) and take both. The last pass counts
  // every inlier at the full threshold.
  const double thr = p_.distance_threshold;
  PlaneModel model = best;
  for (int it = 0; it <= p_.refine_iterations; ++it) {
    inliers_.clear();
    const bool last = it == p_.refine_iterations;
    const double within = last ? thr : 0.5 * thr;
    const Eigen::Vector3f nf = model.normal.cast<float>();
    for (std::uint32_t v : pool_)
      if (std::abs(model.signedDistance(grid_.centroid(v))) < within && agrees(v, nf) && sideOf(v, model) == side)
        inliers_.push_back(v);
    if (last || inliers_.size() < 3) break;
    ++round_;
    for (std::uint32_t v : inliers_) stamp_[v] = round_;
    queue_.clear();
    if (stamp_[seed] == round_) {
      stamp_[seed] = round_ - 1;
      queue_.push_back(seed);
    }
    // The queue runs in search order, its neighbour lists far apart in memory:
    // each is asked for a few voxels ahead.
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      if (q + 8 < queue_.size()) __builtin_prefetch(grid_.neighboursBegin(queue_[q + 8]));
      for (auto nb = grid_.neighboursBegin(queue_[q]); nb != grid_.neighboursEnd(queue_[q]); ++nb)
        if (stamp_[*nb] == round_) {
          stamp_[*nb] = round_ - 1;
          queue_.push_back(*nb);
        }
    }
    ++round_;
    // Noise thicker than half the threshold breaks the patch apart: then the
    // surface is not coherent at that scale and all inliers are used.
    const bool coherent = queue_.size() >= 3 && queue_.size() * 5 >= inliers_.size();
    const PlaneFit fit = refitFromVoxels(grid_, coherent ? queue_ : inliers_);
    if (!fit.ok) break;
    // The fit's sign is arbitrary; the side of the sensors is read against it.
    const bool flip = fit.plane.normal.dot(model.normal) < 0;
    model = fit.plane;
    if (flip) model.flip();
    rms = fit.rms;
  }
  return model;
}

std::vector<std::uint32_t> PlaneSearch::keepComponents(const PlaneModel& model) {
  ++round_;
  for (std::uint32_t v : inliers_) stamp_[v] = round_;
  std::vector<std::uint32_t> kept;
  const double voxelA = voxelArea(1, grid_.voxelSize(), model.normal);
  for (std::uint32_t seed : inliers_) {
    if (stamp_[seed] != round_) continue;
    stamp_[seed] = round_ - 1;  // visited (any value other than `round`)
    queue_.assign(1, seed);
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      if (q + 8 < queue_.size()) __builtin_prefetch(grid_.neighboursBegin(queue_[q + 8]));
      for (auto it = grid_.neighboursBegin(queue_[q]); it != grid_.neighboursEnd(queue_[q]); ++it)
        if (const std::uint32_t n = *it; stamp_[n] == round_) {
          stamp_[n] = round_ - 1;
          queue_.push_back(n);
        }
    }
    if (!o_.enabled || double(queue_.size()) * voxelA >= o_.min_component_area)
      kept.insert(kept.end(), queue_.begin(), queue_.end());
  }
  ++round_;  // keep stamps of this round distinct from the next
  return kept;
}

void PlaneSearch::dropTheStepsOtherSide(const PlaneModel& model, std::vector<std::uint32_t>& kept) {
  StepSplitParams sp;
  sp.threshold = p_.distance_threshold;
  sp.min_voxels = static_cast<std::size_t>(std::ceil(p_.min_area / voxelArea(1, grid_.voxelSize(), model.normal)));
  const std::vector<std::uint32_t> other = voxelsAcrossAStep(grid_, kept, model.normal, sp);
  if (other.empty()) return;
  ++round_;
  for (std::uint32_t v : other) stamp_[v] = round_;
  kept.erase(std::remove_if(kept.begin(), kept.end(), [&](std::uint32_t v) { return stamp_[v] == round_; }),
             kept.end());
  ++round_;
}

std::vector<Plane> PlaneSearch::run(Progress* progress) {
  std::vector<Plane> planes;
  const std::size_t M = grid_.size();
  const std::size_t minPool = std::max<std::size_t>(3, static_cast<std::size_t>(p_.min_remaining_fraction * M));
  int failures = 0;
  const int maxFailures = 5;
  // The pool must still be able to hold a plane of min_area (in the best case, a plane across voxel faces).
  const std::size_t minVoxels = static_cast<std::size_t>(p_.min_area / (grid_.voxelSize() * grid_.voxelSize()));
  while (static_cast<int>(planes.size()) < p_.max_planes && pool_.size() >= std::max(minPool, minVoxels) &&
         failures < maxFailures) {
    checkCancelled(progress);
    const CoarseCells cells = groupByCell(coarse_, used_);
    gatherSample(std::min<std::size_t>(static_cast<std::size_t>(p_.score_samples), pool_.size()));
    drawHypotheses(cells);
    scoreHypotheses();
    PlaneModel best;
    std::size_t bestScore = 0;
    std::uint32_t bestSeed = 0;
    int bestSide = 1;
    for (std::size_t h = 0; h < hyps_.size(); ++h)
      if (scores_[h] > bestScore) {
        bestScore = scores_[h];
        best = hyps_[h];
        bestSeed = seeds_[h];
        bestSide = sides_[h];
      }
    if (bestScore < 3) break;
    double rms = 0;
    const PlaneModel model = refine(best, bestSeed, bestSide, rms);
    std::vector<std::uint32_t> kept = keepComponents(model);
    dropTheStepsOtherSide(model, kept);
    const double area = voxelArea(kept.size(), grid_.voxelSize(), model.normal);
    if (area < p_.min_area || kept.size() < 3) {
      // Too small: these voxels cannot form a plane; drop them from the search.
      ++failures;
      for (std::uint32_t v : inliers_) used_[v] = 1;
    } else {
      failures = 0;
      const PlaneFit fit = refitFromVoxels(grid_, kept);
      Plane plane;
      plane.model = fit.ok ? fit.plane : model;
      plane.rms = fit.ok ? fit.rms : rms;
      plane.voxels = std::move(kept);
      plane.area = area;
      for (std::uint32_t v : plane.voxels) used_[v] = 1;
      planes.push_back(std::move(plane));
    }
    pool_.erase(std::remove_if(pool_.begin(), pool_.end(), [&](std::uint32_t v) { return used_[v] != 0; }),
                pool_.end());
    reportProgress(progress, 1.0 - double(pool_.size()) / double(M), "planes");
  }
  return planes;
}

}  // namespace

std::vector<Plane> extractPlanes(const VoxelGrid& grid, const PlaneParams& p, const OutlierParams& o,
                                 Progress* progress, const ViewSensors* sensors) {
  if (grid.size() < 3) return {};
  PlaneSearch search(grid, p, o, sensors);
  return search.run(progress);
}

}  // namespace seamline::edges
