#pragma once
// The body of the cloud readers' targets (fuzz_pcd, fuzz_ply, fuzz_xyz): the
// input written as a file whose name picks the reader, as for a user.
#include <cstdlib>

#include "core/cloud_io.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

namespace seamline::fuzz {

inline int loadCloudFile(const std::uint8_t* data, std::size_t size, const char* name) {
  const std::string path = scratch().file(name, text(data, size));
  try {
    const PointCloud cloud = loadCloud(path);
    // What a loaded cloud promises the pipelines: one colour per point or none,
    // and an organized cloud's pixels all there. Touch every point (ASan).
    if (!cloud.colors.empty() && cloud.colors.size() != cloud.size()) std::abort();
    if (cloud.isOrganized() && std::size_t(cloud.width) * cloud.height != cloud.size()) std::abort();
    double sum = 0;
    for (const auto& p : cloud.points) sum += p.x() + p.y() + p.z();
    for (const auto& c : cloud.colors) sum += c.r + c.g + c.b;
    volatile double sink = sum;
    (void)sink;
    accepted();
  } catch (const Error&) {
    refused();
  }
  return 0;
}

}  // namespace seamline::fuzz
