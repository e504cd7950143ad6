#pragma once
// The torch along the kept seams, in the cloud's frame (the view's): each
// seam's poses with its weld settings, and, once checked, their clearance to
// the cloud with a work/travel angle that clears them (poses/torch_clearance.h).
// Plain data and functions: the Poses tool runs the check as a job and the
// view, the lines table and the Poses panel show the result.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/weld_settings.h"
#include "core/config.h"
#include "core/oriented_path.h"
#include "core/types.h"
#include "edit/line_set.h"
#include "poses/torch_clearance.h"

namespace seamline {
class Progress;
}

namespace seamline::app {

struct SeamTorch {
  int uid = 0;                     // a line's uid, or a path's pathSeamKey (app/seam_paths.h)
  std::vector<poses::Pose> poses;  // approach, weld ..., retreat; empty with `error`
  std::string error;               // why there are none: a line drawn by hand, a seam the engine refuses
  bool checked = false;            // `clearance` holds the check of these poses
  poses::SeamClearance clearance;
};

struct TorchCheck {
  std::vector<SeamTorch> seams;  // the kept lines, then the kept paths, in the session's order
  double clearance = 0;          // m, what was checked against
  const SeamTorch* find(int uid) const;
  bool checked() const;  // every seam with poses was checked
};

// The kept seams' poses (milliseconds: the UI thread may call it).
TorchCheck torchPoses(const edit::LineSet& lines, const std::vector<OrientedPath>& paths, const WeldSettings& weld);

// The same, and each seam's clearance to `cloud` with a suggestion where a
// pose is too near; seconds on a big cloud: a job's work. Reports to `progress`
// between seams (it throws CancelledError once cancelled). Throws Error for a torch that is no solid.
TorchCheck checkTorchClearance(const PointCloud& cloud, const edit::LineSet& lines,
                               const std::vector<OrientedPath>& paths, const WeldSettings& weld,
                               const TorchParams& torch, Progress* progress);

// The seam's settings with the suggested angles (its own settings from now on).
poses::SeamSettings suggestedSettings(const WeldSettings& weld, const SeamTorch& seam);

}  // namespace seamline::app
