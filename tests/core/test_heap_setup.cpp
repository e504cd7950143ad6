#include "core/heap_setup.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace {

// The VmFlags of the mapping of /proc/self/smaps that holds `address`.
std::string vmFlagsAt(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(':') > line.find(' ')) {
      inside = a >= lo && a < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return {};
}

TEST(HeapSetup, NothingAskedNothingAdvised) {
  seamline::HeapSetup none;
  none.huge_page_bytes = 0;
  EXPECT_FALSE(seamline::setUpHeap(none));
  seamline::HeapSetup trimmed;
  trimmed.keep_freed = false;  // free() would give the reserve back at once
  EXPECT_FALSE(seamline::setUpHeap(trimmed));
}

TEST(HeapSetup, LaterLargeBlocksComeFromTheAdvisedReserve) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer's allocator does not carve blocks from glibc's heap: no
  // reserve is taken (it cost 0.4 s a start), so nothing is advised.
  EXPECT_FALSE(seamline::setUpHeap());
#else
  if (!seamline::setUpHeap()) GTEST_SKIP() << "this kernel has no transparent huge pages (madvise failed)";
  // A block of the pipeline's size, allocated after the set-up: it lies in a
  // mapping marked for huge pages ("hg").
  const std::size_t bytes = std::size_t(32) << 20;
  char* block = static_cast<char*>(std::malloc(bytes));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, bytes);
  const std::string flags = vmFlagsAt(block + bytes / 2);
  std::free(block);
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
#endif
}

// The workbench's "memory is short" reads MemAvailable: a figure between 0 and
// MemTotal.
TEST(HeapSetup, AvailableMemoryIsReadFromTheKernel) {
  std::ifstream meminfo("/proc/meminfo");
  if (!meminfo) GTEST_SKIP() << "no /proc/meminfo";
  std::string key;
  std::uint64_t totalKib = 0;
  meminfo >> key >> totalKib;
  ASSERT_EQ(key, "MemTotal:");
  const std::optional<std::uint64_t> before = seamline::availableMemory();
  ASSERT_TRUE(before.has_value());
  EXPECT_GT(*before, 0u);
  EXPECT_LE(*before, totalKib * 1024);
}

}  // namespace
