// Fuzz target: loadCloud on a .pcd file (the reader chosen by the name, as for a user).
#include "fuzz/fuzz_cloud.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seamline::fuzz::loadCloudFile(data, size, "input.pcd");
}
