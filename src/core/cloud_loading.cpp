#include "core/cloud_loading.h"

#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/progress.h"

namespace seamline {

PointCloud loadCloudInMetres(const std::string& path, const CloudLoadOptions& options) {
  PointCloud cloud = loadCloud(path);
  if (options.scale > 0) {
    scaleCloud(cloud, options.scale);
    return cloud;
  }
  try {
    checkCloudIsInMetres(cloud, path);
  } catch (const Error& e) {
    throw NotInMetresError(e.what(), 0.001);
  }
  return cloud;
}

LoadedClouds loadClouds(const std::vector<std::string>& paths, const CloudLoadOptions& options, Progress* progress) {
  return loadClouds(paths, std::vector<CloudLoadOptions>(paths.size(), options), progress);
}

LoadedClouds loadClouds(const std::vector<std::string>& paths, const std::vector<CloudLoadOptions>& options,
                        Progress* progress) {
  if (options.size() != paths.size()) throw Error("loadClouds: one set of options per cloud");
  std::vector<PointCloud> clouds;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const double n = double(paths.size());
    Progress::Span span(progress, double(i) / n, double(i + 1) / n, "loading");
    clouds.push_back(loadCloudInMetres(paths[i], options[i]));
    if (progress) progress->throwIfCancelled();
  }
  LoadedClouds out;
  out.warnings = overlapWarnings(clouds, paths);
  out.cloud = concatenateClouds(std::move(clouds));
  return out;
}

}  // namespace seamline
