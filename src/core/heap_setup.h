#pragma once
// How a program's heap is set up, once, first thing in main() (the CLI and the
// workbench).
#include <cstddef>
#include <cstdint>
#include <optional>

namespace seamline {

struct HeapSetup {
  // Freed memory stays in the heap (no trimming, no mmap per large block): each
  // pipeline stage frees what the next one allocates, and on virtual machines
  // a first-touch page fault costs more than the arithmetic on that page.
  bool keep_freed = true;
  // Every thread allocates from the main heap (M_ARENA_MAX 1): the workbench
  // runs the engine on a worker thread, and a thread's own arena is fresh
  // memory outside the reserve below (the 307 k sample opened and detected:
  // 25 k page faults with per-thread arenas, 15 k without).
  bool one_arena = true;
  // Bytes of the heap, reserved (not touched) at start-up, that the kernel is
  // asked to back with transparent huge pages (madvise): one fault per 2 MiB
  // instead of 512. 0: none. No effect where THP is off ("never").
  std::size_t huge_page_bytes = std::size_t(512) << 20;
};

// Returns whether the kernel accepted the huge-page advice.
bool setUpHeap(const HeapSetup& setup = {});

// The memory the system can still give without swapping (Linux: MemAvailable
// of /proc/meminfo), in bytes; nullopt where it cannot be read.
std::optional<std::uint64_t> availableMemory();

// The bytes free inside this process's heap (what keep_freed keeps): memory
// the next run reuses without asking the system.
std::uint64_t freeHeapBytes();

// Gives the heap's free memory back to the system (what keep_freed keeps for
// the next run), for when memory is short.
void returnFreedMemory();

}  // namespace seamline
