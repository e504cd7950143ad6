#pragma once
// What the workbench keeps of its detections for fast re-runs, and when it
// lets go. Every result holds its pass-through's kept points and its voxel
// grid (edges::RerunData) so that a parameter change re-runs only the stages it
// affects; the undo history's results hold theirs. When memory is short after
// a run, all of them are dropped: their next re-runs start from the
// pass-through (the same result, a full detection's time). Once dropped, they
// are kept again only when twice as much memory is left as dropping needs: at
// the edge of the threshold, runs would otherwise keep and drop in turn (each
// drop a warning, each next re-run a full one).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace seamline::edges {
struct EdgeResult;
struct RerunData;
}  // namespace seamline::edges

namespace seamline::app {

class RerunMemory {
 public:
  // Bytes the system can still give (MemAvailable, plus the heap's own free
  // memory), nullopt where unknown (then nothing is dropped).
  using Probe = std::function<std::optional<std::uint64_t>()>;
  RerunMemory();
  // Tests give a machine whose memory is short.
  void setProbe(Probe probe) { probe_ = std::move(probe); }

  struct Dropped {
    std::uint64_t bytes = 0;      // what all results held, now freed
    std::uint64_t available = 0;  // what the system had left before
    std::uint64_t needed = 0;     // what keeping it would have needed
    bool still_short = false;     // memory was already short after the last run
  };
  // After `result` landed: remembers its data; when the memory available is
  // under twice that data (a re-run from the pass-through builds a new grid
  // beside the old one, and its transients take about as much again), drops
  // every remembered result's. After a drop the bound is four times, until a
  // run finds that much. Only between jobs: nothing may be reading it.
  std::optional<Dropped> landed(const edges::EdgeResult& result);
  // The last run dropped its data and the next needs the higher bound.
  bool memoryIsShort() const { return short_; }

 private:
  std::uint64_t heldBytes() const;
  Probe probe_;
  bool short_ = false;
  std::vector<std::weak_ptr<edges::RerunData>> held_;
};

}  // namespace seamline::app
