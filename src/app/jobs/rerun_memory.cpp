#include "app/jobs/rerun_memory.h"

#include <algorithm>
#include <set>

#include "core/heap_setup.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_types.h"

namespace seamline::app {

RerunMemory::RerunMemory()
    : probe_([]() -> std::optional<std::uint64_t> {
        // What the system can give and what the heap keeps free for the next run.
        const auto system = availableMemory();
        if (!system) return std::nullopt;
        return *system + freeHeapBytes();
      }) {}

std::uint64_t RerunMemory::heldBytes() const {
  // Results share their kept points across grids: each object counted once.
  std::set<const void*> seen;
  std::uint64_t bytes = 0;
  for (const auto& weak : held_) {
    const auto data = weak.lock();
    if (!data) continue;
    if (data->kept && seen.insert(data->kept.get()).second) bytes += data->kept->memoryBytes();
    if (data->grid && seen.insert(data->grid.get()).second) bytes += data->grid->memoryBytes();
  }
  return bytes;
}

std::optional<RerunMemory::Dropped> RerunMemory::landed(const edges::EdgeResult& result) {
  held_.erase(std::remove_if(held_.begin(), held_.end(), [](const auto& w) { return w.expired(); }), held_.end());
  if (result.rerun && std::none_of(held_.begin(), held_.end(), [&](const auto& w) { return w.lock() == result.rerun; }))
    held_.push_back(result.rerun);
  const std::uint64_t mine = edges::rerunDataBytes(result);
  const std::optional<std::uint64_t> available = probe_ ? probe_() : std::nullopt;
  if (mine == 0 || !available) return std::nullopt;
  const std::uint64_t needed = (short_ ? 4 : 2) * mine;
  if (*available >= needed) {
    short_ = false;
    return std::nullopt;
  }
  Dropped out{heldBytes(), *available, needed, short_};
  short_ = true;
  for (const auto& weak : held_)
    if (const auto data = weak.lock()) data->drop();
  held_.clear();
  returnFreedMemory();
  return out;
}

}  // namespace seamline::app
