#pragma once
// Torch clearance: how near the torch at each pose comes to the scanned part,
// leaving out the seam's own neighbourhood, and a work and travel angle within
// the configured limits that keeps every pose of a seam clear. The torch is
// TorchParams' solid of revolution (core/config.h); the distance is exact to
// that solid (a distance in the half-plane through the tool axis), the cloud
// searched through a k-d tree (nanoflann). Metres; angles in degrees as in
// PoseOptions. The check runs in the cloud's frame: the poses must be too.
#include <Eigen/Core>

#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "poses/torch_poses.h"

namespace seamline::poses {

// Throws Error naming the key for a torch that is not a solid (no nozzle, a
// body narrower than its nozzle) or work/travel limits outside (-90, 90).
void validateTorch(const TorchParams& torch);

// The distance from the torch held at `pose` to `point`: 0 inside it.
double torchDistance(const TorchParams& torch, const Pose& pose, const Eigen::Vector3d& point);

// The cloud as the torch's queries see it: the centroids of the voxels that
// hold at least kMinPoints points. A sensor's noise would otherwise bring the
// nearest of thousands of points some 3 sigma nearer than the surface, and a
// single outlier or flying pixel would flag a pose; a centroid sits on the
// surface (a sharp edge rounds in by up to half a voxel).
class ClearanceCloud {
 public:
  static constexpr int kMinPoints = 3;
  // The voxel for a clearance: half of it, within 1-5 mm.
  static double voxelFor(double clearance);
  ClearanceCloud(const PointCloud& cloud, double voxel);
  ~ClearanceCloud();
  ClearanceCloud(const ClearanceCloud&) = delete;
  ClearanceCloud& operator=(const ClearanceCloud&) = delete;

  std::size_t size() const;  // voxels kept
  // The nearest distance from the torch at `pose` to a point farther than
  // torch.seam_radius from the pose's position; +inf when there is none within
  // `reach` of the torch. The search stops at the first point nearer than
  // `stop_below` (then the result is that point's distance, not the nearest).
  double clearance(const TorchParams& torch, const Pose& pose, double reach, double stop_below = 0) const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

// One seam's poses at given work and travel angles, its other settings kept:
// what the suggestion's search tries. Throws Error for angles the seam cannot
// take (a work angle past one of its planes); the search skips those.
using PoseMaker = std::function<std::vector<Pose>(double work_angle_deg, double travel_angle_deg)>;

struct SeamClearance {
  static constexpr double kFar = std::numeric_limits<double>::infinity();
  std::vector<double> distance;  // m, per pose of the seam (kFar: nothing within the reach)
  double nearest = kFar;         // m, the smallest of them
  std::vector<int> flagged;      // the poses nearer than the clearance
  double reach = 0;              // m; distances beyond it are kFar
  // A work and travel angle within the limits with every pose clear, the
  // nearest to the seam's own (by the sum of the two changes; a 2.5 deg grid);
  // only when some pose is flagged. `suggested` false: none in the limits clears.
  bool suggested = false;
  double work_angle_deg = 0, travel_angle_deg = 0;
  double suggested_nearest = kFar;  // m, the nearest approach with the suggestion
};

// `poses` were made with `work_angle_deg` and `travel_angle_deg`; `remake`
// gives the same seam at other angles (may be empty: no suggestion is searched).
SeamClearance checkClearance(const ClearanceCloud& cloud, const TorchParams& torch, const std::vector<Pose>& poses,
                             double work_angle_deg, double travel_angle_deg, const PoseMaker& remake);

}  // namespace seamline::poses
