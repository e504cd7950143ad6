#pragma once
// One loading policy for the command line and the workbench: the clouds read,
// checked to be in metres (or scaled by the factor the user chose), concatenated
// (step 1 of the edge method), with a warning for each capture that shares
// almost nothing with the others (views of one part that were not registered
// into one frame).
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/types.h"

namespace seamline {

class Progress;

struct CloudLoadOptions {
  // Coordinates multiplied by this first (0.001 for millimetres). 0: none, and
  // each cloud must look like metres.
  double scale = 0;
};

struct LoadedClouds {
  PointCloud cloud;                   // the clouds concatenated, in the order given
  std::vector<std::string> warnings;  // overlaps (see overlapWarnings)
};

// A cloud whose size and spacing say millimetres, opened without a scale: the
// message names the file; suggested_scale is what would make it metres.
class NotInMetresError : public Error {
 public:
  NotInMetresError(const std::string& message, double suggested) : Error(message), suggested_scale(suggested) {}
  double suggested_scale;
};

// One cloud by the policy (the scale applied, or checked to be in metres), not
// joined with others: for views that are moved into one frame first (merge).
PointCloud loadCloudInMetres(const std::string& path, const CloudLoadOptions& options);

// Throws Error (NotInMetresError for the units) naming the file; reports
// progress per file and throws CancelledError when `progress` is cancelled.
LoadedClouds loadClouds(const std::vector<std::string>& paths, const CloudLoadOptions& options, Progress* progress);
// The same, each cloud with its own options (one per path, in their order): a
// session's clouds, each opened at the scale it was opened with.
LoadedClouds loadClouds(const std::vector<std::string>& paths, const std::vector<CloudLoadOptions>& options,
                        Progress* progress);

}  // namespace seamline
