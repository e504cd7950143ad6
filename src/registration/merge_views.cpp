#include "registration/merge_views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "registration/surface_samples.h"

namespace seamline::registration {

namespace {

void checkInputs(const std::vector<PointCloud>& clouds, const std::vector<Eigen::Isometry3d>& flange) {
  if (clouds.empty()) throw Error("merge needs at least one cloud");
  if (clouds.size() != flange.size())
    throw Error("there are " + std::to_string(clouds.size()) + " clouds but " + std::to_string(flange.size()) +
                " flange poses; give one flange pose per cloud, in the clouds' order");
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    const auto& views = clouds[k].views;
    for (std::size_t v = 1; v < views.size(); ++v)
      if (views[v].origin != views[0].origin)
        throw Error("cloud " + std::to_string(k + 1) +
                    " holds several views already (a merged cloud?); merge takes "
                    "single captures, each in its camera frame");
    if (countFinite(clouds[k]) == 0) throw Error("cloud " + std::to_string(k + 1) + " has no valid points");
    if (!flange[k].matrix().allFinite()) throw Error("flange pose " + std::to_string(k + 1) + " is not finite");
  }
}

// The points' voxel for the refinement: 3 x the median spacing of the views, at least 2 mm.
double voxelFor(const std::vector<PointCloud>& clouds, double given) {
  if (given > 0) return given;
  std::vector<double> spacing;
  for (const auto& c : clouds) spacing.push_back(measureExtent(c).spacing);
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return std::max(0.002, 3 * spacing[spacing.size() / 2]);
}

SurfaceSamples moved(const SurfaceSamples& s, const Eigen::Isometry3d& T) {
  SurfaceSamples out;
  out.points.reserve(s.points.size());
  out.normals.reserve(s.normals.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    out.points.push_back(T * s.points[i]);
    out.normals.push_back(T.linear() * s.normals[i]);
  }
  return out;
}

// Every view's samples but `skip`'s, each moved by its current correction.
SurfaceSamples othersOf(const std::vector<SurfaceSamples>& samples, const std::vector<Eigen::Isometry3d>& corrections,
                        std::size_t skip) {
  SurfaceSamples out;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k == skip) continue;
    const SurfaceSamples m = moved(samples[k], corrections[k]);
    out.points.insert(out.points.end(), m.points.begin(), m.points.end());
    out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
  }
  return out;
}

// Each view's fit to the others under the corrections (before or after).
void measureOverlap(const std::vector<SurfaceSamples>& samples, const std::vector<Eigen::Isometry3d>& corrections,
                    double voxel, const IcpOptions& o, MergeResult& r, bool after) {
  const double distance = o.final_distance > 0 ? o.final_distance : 1.5 * voxel;
  const double minCos = std::cos(o.max_normal_angle_deg * kDeg);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const SurfaceSamples others = othersOf(samples, corrections, k);
    const SampleGrid grid(others, distance);
    const OverlapFit f = overlapFit(samples[k], corrections[k], grid, others, distance, minCos);
    (after ? r.views[k].overlap_rms_after : r.views[k].overlap_rms_before) = f.rms;
    if (after) r.views[k].overlap = f.count;
    sum += f.rms * f.rms * double(f.count);
    count += f.count;
  }
  (after ? r.overlap_rms_after : r.overlap_rms_before) = count ? std::sqrt(sum / double(count)) : 0;
}

std::string freeDirections(const ViewReport& v) {
  auto list = [](const std::vector<Eigen::Vector3d>& dirs) {
    std::string s;
    for (const auto& d : dirs) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s(%.2f %.2f %.2f)", s.empty() ? "" : ", ", d.x(), d.y(), d.z());
      s += buf;
    }
    return s;
  };
  std::string s = "it was not moved";
  if (!v.free_translations.empty()) s += " along " + list(v.free_translations);
  if (!v.free_rotations.empty())
    s += std::string(v.free_translations.empty() ? "" : " nor") + " turned about " + list(v.free_rotations);
  return s;
}

// ICP of every view but the first onto the others, `rounds` times.
std::vector<Eigen::Isometry3d> refineViews(const std::vector<SurfaceSamples>& samples, const MergeOptions& o,
                                           double voxel, MergeResult& r, Progress* progress) {
  const std::size_t n = samples.size();
  std::vector<Eigen::Isometry3d> corrections(n, Eigen::Isometry3d::Identity());
  measureOverlap(samples, corrections, voxel, o.icp, r, false);
  for (int round = 0; round < o.rounds; ++round)
    for (std::size_t k = 1; k < n; ++k) {
      reportProgress(progress, (round * (n - 1) + (k - 1)) / double(o.rounds * (n - 1)), "aligning views");
      const SurfaceSamples others = othersOf(samples, corrections, k);
      const IcpResult icp = alignPointToPlane(moved(samples[k], corrections[k]), others, voxel, o.icp);
      ViewReport& v = r.views[k];
      v.refined = icp.enough_overlap;
      v.constrained = icp.constrained;
      v.free_translations = icp.free_translations;
      v.free_rotations = icp.free_rotations;
      if (icp.enough_overlap) corrections[k] = icp.correction * corrections[k];
    }
  measureOverlap(samples, corrections, voxel, o.icp, r, true);
  for (std::size_t k = 1; k < n; ++k) {
    if (!r.views[k].refined)
      r.warnings.push_back("view " + std::to_string(k + 1) + " shares too little surface with the others: left where " +
                           "its flange pose put it");
    else if (r.views[k].constrained < 6)
      r.warnings.push_back("the overlap of view " + std::to_string(k + 1) + " with the others fixes only " +
                           std::to_string(r.views[k].constrained) + " of 6 directions: " + freeDirections(r.views[k]) +
                           " (every surface both see lies along them; the flange pose decides there)");
  }
  r.views[0].refined = true;
  return corrections;
}

}  // namespace

MergeResult mergeViews(const std::vector<PointCloud>& clouds, const std::vector<Eigen::Isometry3d>& flange,
                       const Eigen::Isometry3d& hand_eye, const MergeOptions& o, Progress* progress) {
  checkInputs(clouds, flange);
  const std::size_t n = clouds.size();
  MergeResult r;
  r.views.resize(n);
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t k = 0; k < n; ++k) poses.push_back(flange[k] * hand_eye);
  std::vector<Eigen::Isometry3d> corrections(n, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Vector3d> centroids(n, Eigen::Vector3d::Zero());
  if (o.refine && n > 1) {
    Progress::Span span(progress, 0.0, 0.9, "aligning views");
    r.voxel_size = voxelFor(clouds, o.voxel_size);
    std::vector<SurfaceSamples> samples;
    for (std::size_t k = 0; k < n; ++k) {
      checkCancelled(progress);
      const Eigen::Vector3d sensor = poses[k] * clouds[k].sensor_origin.cast<double>();
      samples.push_back(sampleSurface(clouds[k], 0, clouds[k].size(), poses[k], r.voxel_size, sensor));
      for (const auto& p : samples.back().points) centroids[k] += p / double(samples.back().points.size());
    }
    corrections = refineViews(samples, o, r.voxel_size, r, progress);
  }
  Progress::Span span(progress, 0.9, 1.0, "merging");
  bool colour = true;
  std::size_t total = 0;
  for (const auto& c : clouds) {
    colour = colour && c.hasColor();
    total += countFinite(c);
  }
  PointCloud& out = r.cloud;
  out.points.reserve(total);
  if (colour) out.colors.reserve(total);
  for (std::size_t k = 0; k < n; ++k) {
    checkCancelled(progress);
    const Eigen::Isometry3d pose = corrections[k] * poses[k];
    const Eigen::Matrix3f R = pose.linear().cast<float>();
    const Eigen::Vector3f t = pose.translation().cast<float>();
    const Eigen::Vector3f origin = (pose * clouds[k].sensor_origin.cast<double>()).cast<float>();
    out.views.push_back({static_cast<std::uint32_t>(out.points.size()), origin});
    ViewReport& v = r.views[k];
    for (std::size_t i = 0; i < clouds[k].size(); ++i) {
      const Eigen::Vector3f& p = clouds[k].points[i];
      if (!isFinite(p)) continue;
      out.points.push_back(R * p + t);
      if (colour) out.colors.push_back(clouds[k].colors[i]);
      ++v.points;
    }
    v.sensor_pose = pose;
    v.correction = corrections[k];
    v.correction_rotation_deg = Eigen::AngleAxisd(corrections[k].linear()).angle() / kDeg;
    v.correction_translation = (corrections[k] * centroids[k] - centroids[k]).norm();
  }
  out.sensor_origin = out.views.front().origin;
  out.robot_frame = true;
  out.width = static_cast<std::uint32_t>(out.points.size());
  out.height = 1;
  if (n == 1) out.views.clear();  // one sensor: its origin says it all
  return r;
}

}  // namespace seamline::registration
