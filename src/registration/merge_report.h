#pragma once
// The merge's report: JSON (docs/file-formats.md) and the per-view table.
#include <string>
#include <utility>
#include <vector>

#include "registration/merge_views.h"

namespace seamline::registration {

// `names` are the clouds' files, `timings_ms` the stages with `total` last.
std::string mergeJson(const MergeResult& result, const std::vector<std::string>& names,
                      const std::vector<Eigen::Isometry3d>& flange, bool refined,
                      const std::vector<std::pair<std::string, double>>& timings_ms);
std::string mergeTable(const MergeResult& result, const std::vector<std::string>& names, bool refined);

}  // namespace seamline::registration
