#include "registration/icp.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>

namespace seamline::registration {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The source samples that have a normal, sampled evenly over the directions of
// their normals (Rusinkiewicz and Levoy's normal-space sampling): a table or a
// plate would otherwise outvote the few samples on the faces that fix the
// directions along it.
std::vector<std::uint32_t> sourceSubset(const SurfaceSamples& s, std::size_t max) {
  std::map<int, std::vector<std::uint32_t>> buckets;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Eigen::Vector3d& n = s.normals[i];
    if (n.isZero()) continue;
    // About 20 deg wide buckets on the sphere.
    const int key = static_cast<int>(std::lround(n.x() * 3) + 3) * 49 +
                    static_cast<int>(std::lround(n.y() * 3) + 3) * 7 + static_cast<int>(std::lround(n.z() * 3) + 3);
    buckets[key].push_back(static_cast<std::uint32_t>(i));
  }
  // Equal quotas, a small bucket's unused share going to the others (water filling).
  std::vector<const std::vector<std::uint32_t>*> b;
  std::size_t total = 0;
  for (const auto& [key, v] : buckets) {
    b.push_back(&v);
    total += v.size();
  }
  std::sort(b.begin(), b.end(), [](const auto* x, const auto* y) { return x->size() < y->size(); });
  std::size_t left = std::min(max, total);
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t quota = std::min(b[k]->size(), left / (b.size() - k));
    for (std::size_t j = 0; j < quota; ++j) out.push_back((*b[k])[(2 * j + 1) * b[k]->size() / (2 * quota)]);
    left -= quota;
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Step {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  std::size_t count = 0;
  int constrained = 0;
  std::vector<Eigen::Vector3d> free_translations, free_rotations;
  double size = 0;  // rotation (rad) times the source's radius, plus translation (m)
};

// One linearised point-to-plane step at correspondence distance `d`.
Step solveStep(const SurfaceSamples& source, const std::vector<std::uint32_t>& subset, const Eigen::Isometry3d& T,
               const SampleGrid& grid, const SurfaceSamples& target, double d, double min_cos, double huber) {
  std::vector<std::pair<Eigen::Vector3d, std::int64_t>> matches;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::uint32_t i : subset) {
    const Eigen::Vector3d p = T * source.points[i];
    const std::int64_t j = grid.nearest(p, T.linear() * source.normals[i], d, min_cos);
    if (j < 0) continue;
    matches.emplace_back(p, j);
    c += p;
  }
  Step s;
  s.count = matches.size();
  if (matches.empty()) return s;
  c /= double(matches.size());
  // Rotations about the matched points' centroid, scaled by their radius so
  // that the six unknowns have one unit (m) and their eigenvalues compare.
  double rho2 = 0;
  for (const auto& m : matches) rho2 += (m.first - c).squaredNorm();
  const double rho = std::max(std::sqrt(rho2 / double(matches.size())), 1e-3);
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  for (const auto& [p, j] : matches) {
    const Eigen::Vector3d& q = target.points[j];
    const Eigen::Vector3d& n = target.normals[j];
    const double r = (p - q).dot(n);
    const double w = std::abs(r) <= huber ? 1.0 : huber / std::abs(r);
    Vector6d a;
    a << (p - c).cross(n) / rho, n;
    H += w * a * a.transpose();
    g += w * a * r;
  }
  // Only the directions the overlap constrains move (a truncated solve).
  Eigen::SelfAdjointEigenSolver<Matrix6d> es(H);
  const double top = es.eigenvalues()(5);
  Vector6d x = Vector6d::Zero();
  for (int k = 0; k < 6; ++k) {
    const double l = es.eigenvalues()(k);
    // A direction the overlap fixes holds at least a hundredth of the strongest
    // one's support; below, noise in the normals and the overlap's edges decide it.
    if (!(l > 1e-2 * top)) {
      const Vector6d v = es.eigenvectors().col(k);
      (v.head<3>().norm() > v.tail<3>().norm() ? s.free_rotations : s.free_translations)
          .push_back((v.head<3>().norm() > v.tail<3>().norm() ? v.head<3>() : v.tail<3>()).normalized());
      continue;
    }
    ++s.constrained;
    x -= es.eigenvectors().col(k) * (es.eigenvectors().col(k).dot(g) / l);
  }
  const Eigen::Vector3d omega = x.head<3>() / rho, t = x.tail<3>();
  const double angle = omega.norm();
  const Eigen::Matrix3d R =
      angle > 1e-15 ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  s.delta.linear() = R;
  s.delta.translation() = c + t - R * c;
  s.size = angle * rho + t.norm();
  return s;
}

}  // namespace

OverlapFit overlapFit(const SurfaceSamples& source, const Eigen::Isometry3d& pose, const SampleGrid& target,
                      const SurfaceSamples& target_samples, double distance, double min_cos) {
  OverlapFit f;
  double sum = 0;
  for (std::size_t i = 0; i < source.points.size(); ++i) {
    if (source.normals[i].isZero()) continue;
    const Eigen::Vector3d p = pose * source.points[i];
    const std::int64_t j = target.nearest(p, pose.linear() * source.normals[i], distance, min_cos);
    if (j < 0) continue;
    const double r = (p - target_samples.points[j]).dot(target_samples.normals[j]);
    sum += r * r;
    ++f.count;
  }
  f.rms = f.count ? std::sqrt(sum / double(f.count)) : 0;
  return f;
}

IcpResult alignPointToPlane(const SurfaceSamples& source, const SurfaceSamples& target, double voxel,
                            const IcpOptions& o) {
  IcpResult r;
  const double finalD = o.final_distance > 0 ? o.final_distance : 1.5 * voxel;
  const double startD = std::max(o.max_distance, finalD);
  const double minCos = std::cos(o.max_normal_angle_deg * M_PI / 180.0);
  // Averaged in voxels the noise is below a voxel: larger residuals are outliers.
  const double huber = 0.3 * voxel;
  const SampleGrid grid(target, finalD);
  const std::vector<std::uint32_t> subset = sourceSubset(source, o.max_source_samples);
  const OverlapFit before = overlapFit(source, Eigen::Isometry3d::Identity(), grid, target, finalD, minCos);
  r.rms_before = before.rms;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  double d = startD;
  for (int it = 0; it < o.max_iterations; ++it) {
    const Step s = solveStep(source, subset, T, grid, target, d, minCos, huber);
    if (s.count < o.min_correspondences) break;
    r.enough_overlap = true;
    r.constrained = s.constrained;
    r.free_translations = s.free_translations;
    r.free_rotations = s.free_rotations;
    T = s.delta * T;
    r.iterations = it + 1;
    if (d <= finalD && s.size < 1e-6) break;
    d = std::max(finalD, 0.75 * d);
  }
  if (!r.enough_overlap) T = Eigen::Isometry3d::Identity();
  const OverlapFit after = overlapFit(source, T, grid, target, finalD, minCos);
  r.correction = T;
  r.rms_after = after.rms;
  r.correspondences = after.count;
  return r;
}

}  // namespace seamline::registration
