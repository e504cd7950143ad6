#include "poses/torch_clearance.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "core/grid_key.h"

namespace seamline::poses {

namespace {

// The torch's outline in the half-plane through its axis: a (m back from the
// tool centre point along -z) and r (m from the axis).
struct Profile {
  double a0, a1, a2;  // the nozzle's front and back, the body's end
  double rn, rb;      // the nozzle's and the body's far end's radii

  explicit Profile(const TorchParams& t)
      : a0(t.tip_distance),
        a1(t.tip_distance + t.nozzle_length),
        a2(t.tip_distance + t.nozzle_length + t.body_length),
        rn(t.nozzle_radius),
        rb(t.body_radius) {}

  double radiusAt(double a) const { return a <= a1 || a2 <= a1 ? rn : rn + (rb - rn) * (a - a1) / (a2 - a1); }
  double maxRadius() const { return std::max(rn, rb); }
};

double segmentDistance(double pa, double pr, double xa, double xr, double ya, double yr) {
  const double da = ya - xa, dr = yr - xr;
  const double len2 = da * da + dr * dr;
  const double t = len2 > 0 ? std::clamp(((pa - xa) * da + (pr - xr) * dr) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(pa - (xa + t * da), pr - (xr + t * dr));
}

// The distance from (a, r), r >= 0, to the outline's solid.
double profileDistance(const Profile& p, double a, double r) {
  if (a >= p.a0 && a <= p.a2 && r <= p.radiusAt(a)) return 0;
  double d = segmentDistance(a, r, p.a0, 0, p.a0, p.rn);           // the nozzle's front
  d = std::min(d, segmentDistance(a, r, p.a0, p.rn, p.a1, p.rn));  // its side
  d = std::min(d, segmentDistance(a, r, p.a1, p.rn, p.a2, p.rb));  // the cone
  return std::min(d, segmentDistance(a, r, p.a2, p.rb, p.a2, 0));  // the body's end
}

struct Points {
  std::vector<Eigen::Vector3f> xyz;
  std::size_t kdtree_get_point_count() const { return xyz.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return xyz[i][static_cast<int>(dim)]; }
  template <class Box> bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Points>, Points, 3, std::uint32_t>;

// nanoflann's result set, keeping only the nearest torch distance of the points in a sphere.
struct NearestToTorch {
  const Points& points;
  const Profile& profile;
  const Pose& pose;
  double seam_radius2, reach, stop_below;
  float radius2;
  double nearest = SeamClearance::kFar;

  void init() {}
  std::size_t size() const { return 0; }
  bool full() const { return true; }
  float worstDist() const { return radius2; }
  bool addPoint(float dist2, std::uint32_t index) {
    if (dist2 >= radius2) return true;
    const Eigen::Vector3d rel = points.xyz[index].cast<double>() - pose.position;
    if (rel.squaredNorm() < seam_radius2) return true;
    const Eigen::Vector3d z = pose.orientation * Eigen::Vector3d::UnitZ();
    const double axial = -rel.dot(z);
    const double radial = (rel + axial * z).norm();
    const double d = profileDistance(profile, axial, radial);
    if (d <= reach) nearest = std::min(nearest, d);
    return nearest >= stop_below;  // false ends the search
  }
};

}  // namespace

struct ClearanceCloud::Index {
  Points points;
  Tree tree;
  Index(Points p) : points(std::move(p)), tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree.buildIndex();
  }
};

void validateTorch(const TorchParams& t) {
  auto fail = [](const std::string& what) { throw Error("torch: " + what); };
  if (!(t.nozzle_radius > 0) || !(t.nozzle_length > 0)) fail("nozzle_radius and nozzle_length must be above 0");
  if (!(t.body_radius >= t.nozzle_radius)) fail("body_radius must be at least nozzle_radius (the body widens)");
  if (!(t.tip_distance >= 0) || !(t.body_length >= 0) || !(t.clearance >= 0) || !(t.seam_radius >= 0))
    fail("tip_distance, body_length, clearance and seam_radius must not be negative");
  for (const Range* r : {&t.work_limits, &t.travel_limits})
    if (!(r->min > -90 && r->max < 90 && r->min <= r->max))
      fail("work_limits and travel_limits must be [min, max] within (-90, 90) deg");
}

double torchDistance(const TorchParams& torch, const Pose& pose, const Eigen::Vector3d& point) {
  const Eigen::Vector3d rel = point - pose.position;
  const Eigen::Vector3d z = pose.orientation * Eigen::Vector3d::UnitZ();
  const double axial = -rel.dot(z);
  return profileDistance(Profile(torch), axial, (rel + axial * z).norm());
}

double ClearanceCloud::voxelFor(double clearance) { return std::clamp(clearance / 2, 0.001, 0.005); }

ClearanceCloud::ClearanceCloud(const PointCloud& cloud, double voxel) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    if (cloud.points[i].allFinite())
      keyed.emplace_back(cellKey(cloud.points[i].cast<double>(), voxel), static_cast<std::uint32_t>(i));
  std::sort(keyed.begin(), keyed.end());
  Points p;
  for (std::size_t a = 0, b = 0; a < keyed.size(); a = b) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (b = a; b < keyed.size() && keyed[b].first == keyed[a].first; ++b)
      sum += cloud.points[keyed[b].second].cast<double>();
    if (b - a >= static_cast<std::size_t>(kMinPoints)) p.xyz.push_back((sum / double(b - a)).cast<float>());
  }
  index_ = std::make_unique<Index>(std::move(p));
}

ClearanceCloud::~ClearanceCloud() = default;

std::size_t ClearanceCloud::size() const { return index_->points.xyz.size(); }

double ClearanceCloud::clearance(const TorchParams& torch, const Pose& pose, double reach, double stop_below) const {
  if (index_->points.xyz.empty()) return SeamClearance::kFar;
  const Profile profile(torch);
  const Eigen::Vector3d z = pose.orientation * Eigen::Vector3d::UnitZ();
  // Spheres along the axis that together hold the torch grown by `reach`; each
  // about as long as the torch is wide, so that they hold little else.
  const double from = std::max(0.0, profile.a0 - reach), to = profile.a2 + reach;
  const double piece = std::max(2 * profile.maxRadius(), 0.005);
  const int n = std::max(1, static_cast<int>(std::ceil((to - from) / piece)));
  const double len = (to - from) / n;
  NearestToTorch result{index_->points, profile, pose, torch.seam_radius * torch.seam_radius, reach, stop_below, 0.0f};
  for (int i = 0; i < n && result.nearest >= stop_below; ++i) {
    const double mid = from + (i + 0.5) * len;
    const double r = std::max(profile.radiusAt(std::clamp(mid - len / 2, profile.a0, profile.a2)),
                              profile.radiusAt(std::clamp(mid + len / 2, profile.a0, profile.a2)));
    const double radius = std::hypot(len / 2, r + reach);
    const Eigen::Vector3f centre = (pose.position - mid * z).cast<float>();
    result.radius2 = static_cast<float>(radius * radius);
    index_->tree.findNeighbors(result, centre.data(), nanoflann::SearchParams());
  }
  return result.nearest;
}

namespace {

// The poses' nearest approach, stopping at the first one under `clear`.
bool allClear(const ClearanceCloud& cloud, const TorchParams& torch, const std::vector<Pose>& poses, double clear) {
  for (const Pose& p : poses)
    if (cloud.clearance(torch, p, clear, clear) < clear) return false;
  return true;
}

struct Candidate {
  double work, travel, change;
};

std::vector<Candidate> candidates(const TorchParams& torch, double work0, double travel0) {
  constexpr double kStep = 2.5;  // deg: finer than a torch is set by hand, coarse enough to search quickly
  std::vector<Candidate> out;
  const auto grid = [&](const Range& r, double own, auto&& each) {
    const int lo = static_cast<int>(std::ceil((r.min - own) / kStep)),
              hi = static_cast<int>(std::floor((r.max - own) / kStep));
    for (int k = lo; k <= hi; ++k) each(own + k * kStep);
  };
  grid(torch.work_limits, work0, [&](double w) {
    grid(torch.travel_limits, travel0, [&](double t) {
      if (w != work0 || t != travel0) out.push_back({w, t, std::abs(w - work0) + std::abs(t - travel0)});
    });
  });
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.change < b.change; });
  return out;
}

}  // namespace

SeamClearance checkClearance(const ClearanceCloud& cloud, const TorchParams& torch, const std::vector<Pose>& poses,
                             double work_angle_deg, double travel_angle_deg, const PoseMaker& remake) {
  validateTorch(torch);
  SeamClearance out;
  // Far enough to show how much room a clear pose has, near enough to stay a local search.
  out.reach = std::max(4 * torch.clearance, 0.02);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double d = cloud.clearance(torch, poses[i], out.reach);
    out.distance.push_back(d);
    out.nearest = std::min(out.nearest, d);
    if (d < torch.clearance) out.flagged.push_back(static_cast<int>(i));
  }
  if (out.flagged.empty() || !remake) return out;
  for (const Candidate& c : candidates(torch, work_angle_deg, travel_angle_deg)) {
    std::vector<Pose> tried;
    try {
      tried = remake(c.work, c.travel);
    } catch (const Error&) {
      continue;  // an angle this seam cannot take
    }
    if (!allClear(cloud, torch, tried, torch.clearance)) continue;
    out.suggested = true;
    out.work_angle_deg = c.work;
    out.travel_angle_deg = c.travel;
    for (const Pose& p : tried)
      out.suggested_nearest = std::min(out.suggested_nearest, cloud.clearance(torch, p, out.reach));
    break;
  }
  return out;
}

}  // namespace seamline::poses
