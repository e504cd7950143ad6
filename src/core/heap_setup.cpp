#include "core/heap_setup.h"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

// Under AddressSanitizer malloc is the sanitizer's: the reserve would not be in
// glibc's heap, and poisoning then quarantining 512 MiB cost 0.4 s of the ASan
// CLI's 0.8 s start (the end-to-end suite starts the CLI hundreds of times).
#if defined(__SANITIZE_ADDRESS__)
#define SEAMLINE_HEAP_IS_THE_SANITIZERS true
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SEAMLINE_HEAP_IS_THE_SANITIZERS true
#endif
#endif
#ifndef SEAMLINE_HEAP_IS_THE_SANITIZERS
#define SEAMLINE_HEAP_IS_THE_SANITIZERS false
#endif

namespace seamline {

bool setUpHeap(const HeapSetup& setup) {
  if (setup.keep_freed) {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
  if (setup.one_arena) mallopt(M_ARENA_MAX, 1);
  // The reserve comes from the top of the heap (below the mmap threshold) and
  // goes straight back to it, untouched: later blocks are carved from memory
  // that carries the advice. Only with the heap kept, or free() trims it away.
  if (SEAMLINE_HEAP_IS_THE_SANITIZERS || !setup.keep_freed || setup.huge_page_bytes == 0 ||
      setup.huge_page_bytes >= (std::size_t(1) << 30))
    return false;
  // Under a tight address-space limit (ulimit -v) the reserve would be taken
  // from what the program needs: then go without.
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      limit.rlim_cur < 8 * static_cast<rlim_t>(setup.huge_page_bytes))
    return false;
  void* block = std::malloc(setup.huge_page_bytes);
  if (block == nullptr) return false;
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(block) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(block) + setup.huge_page_bytes) & ~(kHuge - 1);
  const bool advised = end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0;
  std::free(block);
  return advised;
}

std::optional<std::uint64_t> availableMemory() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  std::uint64_t kib = 0;
  while (in >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024;
    std::getline(in, unit);  // the rest of the line (" kB")
  }
  return std::nullopt;
}

std::uint64_t freeHeapBytes() {
#if !SEAMLINE_HEAP_IS_THE_SANITIZERS
  return mallinfo2().fordblks;
#else
  return 0;
#endif
}

void returnFreedMemory() {
#if !SEAMLINE_HEAP_IS_THE_SANITIZERS
  malloc_trim(0);
#endif
}

}  // namespace seamline
