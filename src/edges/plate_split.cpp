#include "edges/plate_split.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>

#include "edges/plane_extraction.h"

namespace seamline::edges {

namespace {

// A plane's inliers on a raster in its own coordinates.
struct Footprint {
  Eigen::Vector3d origin, e1, e2;
  double cell = 0.001;
  int W = 0, H = 0;
  std::vector<std::uint8_t> occ;  // a point in the cell
  std::uint8_t at(int x, int y) const { return x < 0 || y < 0 || x >= W || y >= H ? 0 : occ[std::size_t(y) * W + x]; }
  Eigen::Vector2d coords(const Eigen::Vector3d& p) const { return {(p - origin).dot(e1), (p - origin).dot(e2)}; }
};

bool makeFootprint(const PointCloud& cloud, const Plane& p, double cell, int margin, std::size_t max_cells,
                   Footprint& f) {
  f.e1 = (std::abs(p.model.normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
             .cross(p.model.normal)
             .normalized();
  f.e2 = p.model.normal.cross(f.e1);
  f.cell = cell;
  Eigen::Vector2d lo(1e18, 1e18), hi(-1e18, -1e18);
  f.origin = p.centroid;
  for (std::uint32_t i : p.inliers) {
    const Eigen::Vector2d q = f.coords(cloud.points[i].cast<double>());
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (p.inliers.empty()) return false;
  const double w = (hi.x() - lo.x()) / cell + 1 + 2 * margin, h = (hi.y() - lo.y()) / cell + 1 + 2 * margin;
  if (w * h > double(max_cells)) return false;
  f.W = static_cast<int>(w);
  f.H = static_cast<int>(h);
  f.origin = p.centroid + (lo.x() - margin * cell) * f.e1 + (lo.y() - margin * cell) * f.e2;
  f.occ.assign(std::size_t(f.W) * f.H, 0);
  for (std::uint32_t i : p.inliers) {
    const Eigen::Vector2d q = f.coords(cloud.points[i].cast<double>()) / cell;
    const int x = std::clamp(static_cast<int>(q.x()), 0, f.W - 1), y = std::clamp(static_cast<int>(q.y()), 0, f.H - 1);
    f.occ[std::size_t(y) * f.W + x] = 1;
  }
  return true;
}

// Binary dilation by a (2r+1)^2 square, separable, with running counts that
// move along the rows (the column pass keeps one count per column).
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& in, int W, int H, int r) {
  std::vector<std::uint8_t> rows(in.size(), 0), out(in.size(), 0);
  for (int y = 0; y < H; ++y) {
    const std::uint8_t* src = &in[std::size_t(y) * W];
    std::uint8_t* dst = &rows[std::size_t(y) * W];
    int count = 0;
    for (int x = 0; x < std::min(W, r); ++x) count += src[x];
    for (int x = 0; x < W; ++x) {
      if (x + r < W) count += src[x + r];
      if (x - r - 1 >= 0) count -= src[x - r - 1];
      dst[x] = count > 0;
    }
  }
  std::vector<int> count(W, 0);
  for (int y = 0; y < std::min(H, r); ++y)
    for (int x = 0; x < W; ++x) count[x] += rows[std::size_t(y) * W + x];
  for (int y = 0; y < H; ++y) {
    if (y + r < H)
      for (int x = 0; x < W; ++x) count[x] += rows[std::size_t(y + r) * W + x];
    if (y - r - 1 >= 0)
      for (int x = 0; x < W; ++x) count[x] -= rows[std::size_t(y - r - 1) * W + x];
    std::uint8_t* dst = &out[std::size_t(y) * W];
    for (int x = 0; x < W; ++x) dst[x] = count[x] > 0;
  }
  return out;
}

// Closing: what a square of side 2r+1 cannot pass through is filled.
std::vector<std::uint8_t> close(const std::vector<std::uint8_t>& occ, int W, int H, int r) {
  std::vector<std::uint8_t> d = dilate(occ, W, H, r);
  for (auto& v : d) v = !v;
  std::vector<std::uint8_t> e = dilate(d, W, H, r);
  for (auto& v : e) v = !v;
  return e;
}

struct Channel {
  Eigen::Vector2d point, dir;  // in the footprint's coordinates, m (dir unit, along the gap)
};

// The strongest straight lines through the empty cells inside the footprint
// (cells the closing filled): a gap leaves a row of them even where noise puts a
// stray point into it. Hough transform, 1 deg and one cell per bin; up to
// `count` peaks, each at least 5 deg or 5 cells from the ones before.
std::vector<std::pair<double, double>> houghLines(const std::vector<std::uint8_t>& empty, const Footprint& f,
                                                  double min_votes, int count) {
  const int T = 180;
  const double diag = std::hypot(f.W, f.H);
  const int R = static_cast<int>(2 * diag) + 2;
  std::vector<int> acc(static_cast<std::size_t>(T) * R, 0);
  std::vector<double> c(T), s(T);
  for (int t = 0; t < T; ++t) {
    c[t] = std::cos(t * M_PI / T);
    s[t] = std::sin(t * M_PI / T);
  }
  for (int y = 0; y < f.H; ++y)
    for (int x = 0; x < f.W; ++x) {
      if (!empty[std::size_t(y) * f.W + x]) continue;
      for (int t = 0; t < T; ++t)
        ++acc[std::size_t(t) * R + static_cast<int>((x + 0.5) * c[t] + (y + 0.5) * s[t] + diag)];
    }
  std::vector<std::pair<double, double>> lines;
  for (int n = 0; n < count; ++n) {
    const auto best = std::max_element(acc.begin(), acc.end());
    if (*best < min_votes) break;
    const int i = static_cast<int>(best - acc.begin()), t0 = i / R, r0 = i % R;
    lines.emplace_back(double(t0) * M_PI / T, (double(r0) - diag + 0.5) * f.cell);
    for (int t = t0 - 5; t <= t0 + 5; ++t)
      for (int r = r0 - 5; r <= r0 + 5; ++r) {
        const int tt = (t + T) % T,
                  rr = t < 0 || t >= T ? static_cast<int>(2 * diag) - r : r;  // theta wraps with rho negated
        if (rr >= 0 && rr < R) acc[std::size_t(tt) * R + rr] = 0;
      }
  }
  return lines;
}

// The gap across the line (theta, rho), refined on the plane's points: of the
// directions within 1.5 deg, the one whose profile across the line has the
// widest run of empty 0.25 mm bins between two occupied sides. False when no
// run is a bin wider than the sampling's blur (0.75 mm) or either side is thin,
// or when it does not run between plate on both sides over most of the `chord`
// (m) the line cuts through the footprint.
bool refineGap(const std::vector<Eigen::Vector2d>& pts, double theta, double rho, double max_opening, double chord,
               double min_run, Channel& out) {
  const double bin = 0.00025, half = max_opening + 0.004;
  const int B = static_cast<int>(2 * half / bin) + 1;
  double bestRun = 0, bestDt = 0;
  // 0.5 deg steps, then 0.1 deg around the best of them.
  std::vector<double> steps;
  for (double dt = -1.5; dt <= 1.5001; dt += 0.5) steps.push_back(dt);
  for (std::size_t si = 0; si < steps.size(); ++si) {
    if (si == 7)
      for (double dt = bestDt - 0.4; dt <= bestDt + 0.4001; dt += 0.1) steps.push_back(dt);
    const double dt = steps[si];
    const double th = theta + dt * M_PI / 180;
    const Eigen::Vector2d n(std::cos(th), std::sin(th));
    std::vector<int> h(B, 0);
    for (const auto& q : pts) {
      const double u = q.dot(n) - rho;
      if (u > -half && u < half) ++h[static_cast<int>((u + half) / bin)];
    }
    std::vector<int> sorted(h);
    std::nth_element(sorted.begin(), sorted.begin() + B * 3 / 4, sorted.end());
    const int plateau = sorted[B * 3 / 4];
    if (plateau < 4) continue;
    int run = 0, bestStart = 0, bestLen = 0;
    for (int k = 0; k < B; ++k) {
      run = h[k] * 10 <= plateau ? run + 1 : 0;
      if (run > bestLen) {
        bestLen = run;
        bestStart = k - run + 1;
      }
    }
    // Both sides of the run must be the plate: occupied bins within 3 mm.
    const int side = static_cast<int>(0.003 / bin);
    int left = 0, right = 0;
    for (int k = std::max(0, bestStart - side); k < bestStart; ++k) left += h[k] * 2 >= plateau;
    for (int k = bestStart + bestLen; k < std::min(B, bestStart + bestLen + side); ++k) right += h[k] * 2 >= plateau;
    if (left * 2 < side || right * 2 < side || bestLen * bin > max_opening) continue;
    if (bestLen * bin > bestRun) {
      bestRun = bestLen * bin;
      bestDt = dt;
      const double u = -half + (bestStart + 0.5 * bestLen) * bin + rho;
      out.point = u * n;
      out.dir = Eigen::Vector2d(-n.y(), n.x());
    }
  }
  if (bestRun < min_run) return false;
  // The gap runs the whole way: in every 30 mm piece along it with plate on
  // both sides, its band holds under a fifth of the density beside it.
  const Eigen::Vector2d n(out.dir.y(), -out.dir.x());
  const double uc = out.point.dot(n), w = 0.5 * bestRun;
  // Plate means the plate beside the gap and still 12-15 mm away (not a sliver).
  std::map<long, std::array<int, 5>> pieces;  // inside, left, right, far left, far right
  for (const auto& q : pts) {
    const double u = q.dot(n) - uc, t = q.dot(out.dir);
    auto& c = pieces[static_cast<long>(std::floor(t / 0.03))];
    if (std::abs(u) < w)
      ++c[0];
    else if (u <= -w && u > -w - 0.003)
      ++c[1];
    else if (u >= w && u < w + 0.003)
      ++c[2];
    else if (u <= -w - 0.012 && u > -w - 0.015)
      ++c[3];
    else if (u >= w + 0.012 && u < w + 0.015)
      ++c[4];
  }
  int with = 0, failed = 0;
  for (const auto& [key, c] : pieces) {
    if (c[1] == 0 || c[2] == 0 || c[3] == 0 || c[4] == 0) continue;
    ++with;
    failed += c[0] * 0.003 > 0.2 * 2 * w * 0.5 * (c[1] + c[2]);
  }
  // ... and plate lies on both sides of it along most of its way across the footprint.
  return with >= 2 && failed * 4 <= with && (with - failed) * 0.03 >= 0.6 * chord;
}

// The plane's points on one side of the cut, refit; false when too few.
bool half(const PointCloud& cloud, const VoxelGrid& grid, const Plane& p, const Footprint& f, const Channel& c,
          double sign, double threshold, double min_area, Plane& out) {
  const Eigen::Vector2d n2(-c.dir.y(), c.dir.x());
  auto side = [&](const Eigen::Vector3d& q) { return sign * (f.coords(q) - c.point).dot(n2) > 0; };
  Moments m;
  const Eigen::Vector3d ref = grid.reference();
  for (std::uint32_t i : p.inliers)
    if (side(cloud.points[i].cast<double>())) m.add(cloud.points[i].cast<double>() - ref);
  const PlaneFit fit = fitPlane(m, ref);
  if (!fit.ok) return false;
  out = p;
  out.model = fit.plane;
  if (out.model.normal.dot(p.model.normal) < 0) out.model.flip();
  out.inliers.clear();
  out.voxels.clear();
  Moments kept;
  out.min = Eigen::Vector3d::Constant(1e18);
  out.max = -out.min;
  for (std::uint32_t i : p.inliers) {
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    if (!side(q) || std::abs(out.model.signedDistance(q)) > threshold) continue;
    out.inliers.push_back(i);
    kept.add(q - ref);
    out.min = out.min.cwiseMin(q);
    out.max = out.max.cwiseMax(q);
  }
  for (std::uint32_t v : p.voxels)
    if (side(grid.centroid(v))) out.voxels.push_back(v);
  const PlaneFit k = fitPlane(kept, ref);
  out.rms = k.ok ? k.rms : fit.rms;
  out.centroid = k.ok ? k.centroid : fit.centroid;
  out.area = voxelArea(out.voxels.size(), grid.voxelSize(), out.model.normal);
  return out.area >= min_area && out.inliers.size() >= 10;
}

}  // namespace

int splitPlates(const PointCloud& cloud, const VoxelGrid& grid, std::vector<Plane>& planes, const PlateSplitParams& p) {
  int cuts = 0;
  const int r = static_cast<int>(std::ceil(p.max_opening / p.cell)) + 1;
  const std::size_t limit = 2 * planes.size() + 2;
  // The background (three times the area of any other plane, with parts on it:
  // the table or floor) is not searched: plates side by side are parts.
  // Parts stand on its free side: two plates of a butt taken as one plane are
  // as dominant beside their own edge faces, which lie behind it. Where that
  // side is a guess, dominance alone decides (as before).
  std::size_t background = planes.size();
  for (std::size_t i = 0; i < planes.size() && planes.size() > 1; ++i) {
    bool dominates = true, carries = !planes[i].oriented_by_viewpoint;
    for (std::size_t j = 0; j < planes.size(); ++j) {
      dominates = dominates && (i == j || planes[i].area >= 3 * planes[j].area);
      carries = carries || (i != j && planes[i].model.signedDistance(planes[j].centroid) > p.threshold);
    }
    if (dominates && carries) background = i;
  }
  for (std::size_t k = 0; k < planes.size() && static_cast<std::size_t>(cuts) < limit; ++k) {
    if (k == background) continue;
    Footprint f;
    if (!makeFootprint(cloud, planes[k], p.cell, r + 2, p.max_cells, f)) continue;
    const std::vector<std::uint8_t> closed = close(f.occ, f.W, f.H, r);
    std::vector<std::uint8_t> empty(closed.size());
    for (std::size_t i = 0; i < empty.size(); ++i) empty[i] = closed[i] && !f.occ[i];
    // A gap leaves at least a tenth of the cells along it empty (noise puts
    // stray points into the others); the line must cross the footprint. A gap
    // not much wider than the raster's cells (3 mm at 2.4 mm cells: the Kinect
    // at 0.6 m) leaves fewer, and the footprint's ragged outline gives the
    // strongest lines: the four strongest with a tenth, or any of the twelve
    // with a twentieth whose gap on the points is wider than the scan lines lie apart
    // (the empty bands between two scan lines are no gap).
    Channel gap;
    bool refined = false;
    std::vector<Eigen::Vector2d> all, pts;
    int rank = 0;
    for (const auto& [theta, rho] : houghLines(empty, f, std::max(8.0, 0.2 * p.min_length / p.cell), 12)) {
      const Eigen::Vector2d n(std::cos(theta), std::sin(theta)), d(-n.y(), n.x());
      int chord = 0, hits = 0;
      for (double t = -std::hypot(f.W, f.H) * f.cell; t <= std::hypot(f.W, f.H) * f.cell; t += f.cell) {
        const Eigen::Vector2d q = (rho * n + t * d) / f.cell;
        const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y());
        if (x < 0 || y < 0 || x >= f.W || y >= f.H || !closed[std::size_t(y) * f.W + x]) continue;
        ++chord;
        hits += empty[std::size_t(y) * f.W + x];
      }
      const bool strong = rank++ < 4 && hits * 10 >= chord;
      if ((!strong && hits * 20 < chord) || chord * f.cell < p.min_length) continue;
      if (all.empty()) {
        // Reserved: grown by doubling, the pages of a big plane's copy cost more than the projection.
        all.reserve(planes[k].inliers.size());
        for (std::uint32_t i : planes[k].inliers) all.push_back(f.coords(cloud.points[i].cast<double>()));
      }
      pts.clear();
      for (const auto& q : all)
        if (std::abs(q.dot(n) - rho) < p.max_opening + 0.012) pts.push_back(q);
      const double minRun = strong ? 0.00075 : std::max(0.00075, p.line_spacing);
      if ((refined = refineGap(pts, theta, rho, p.max_opening, chord * f.cell, minRun, gap))) break;
    }
    if (!refined) continue;
    Plane left, right;
    if (!half(cloud, grid, planes[k], f, gap, 1, p.threshold, p.min_area, left) ||
        !half(cloud, grid, planes[k], f, gap, -1, p.threshold, p.min_area, right))
      continue;
    planes[k] = std::move(left);
    planes.push_back(std::move(right));
    ++cuts;
    --k;  // each half is searched again (a plate between two gaps)
  }
  return cuts;
}

}  // namespace seamline::edges
