#include "edges/voxel_numbering.h"

#include <omp.h>

#include <algorithm>
#include <new>

#include "core/grid_key.h"

namespace seamline::edges {

namespace {
constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

// One hash for a cell of one capture; capture 0 hashes as the key alone.
inline std::uint64_t slotHash(std::uint64_t k, std::uint32_t view) {
  return mixCellKey(k ^ (std::uint64_t(view) * 0x9E3779B97F4A7C15ULL));
}

// The cells of one range of points, numbered in the order met: open
// addressing with linear probing, key and number side by side (one cache miss
// a probe, not two). One a thread, each on cache lines of its own: an insert
// writes the ends of its lists.
class alignas(64) FirstSeen {
 public:
  FirstSeen() { rehash(1 << 15); }
  std::size_t size() const { return keys.size(); }
  // Room for `cells` at half load without regrowth (each regrowth rehashes
  // the table and touches fresh memory: page faults on first use).
  void reserve(std::size_t cells) {
    if (2 * cells > slots_.size()) rehash(cells);
    keys.reserve(cells);
    views.reserve(cells);
  }
  std::uint32_t insert(std::uint64_t key, std::uint32_t view) {
    if ((size() + 1) * 2 > slots_.size()) rehash(size() + 1);
    std::size_t s = slotHash(key, view) & mask_;
    for (; slots_[s].key != kEmpty; s = (s + 1) & mask_)
      if (slots_[s].key == key && slots_[s].view == view) return slots_[s].number;
    const auto number = static_cast<std::uint32_t>(size());
    slots_[s] = {key, number, view};
    keys.push_back(key);
    views.push_back(view);
    return number;
  }
  std::int64_t find(std::uint64_t key, std::uint32_t view) const {
    for (std::size_t s = slotHash(key, view) & mask_; slots_[s].key != kEmpty; s = (s + 1) & mask_)
      if (slots_[s].key == key && slots_[s].view == view) return slots_[s].number;
    return -1;
  }

  std::vector<std::uint64_t> keys;   // per number
  std::vector<std::uint32_t> views;  // per number

 private:
  // Doubles the table, or more until `cells` fit at half load.
  void rehash(std::size_t cells) {
    std::size_t cap = slots_.empty() ? 1 << 16 : slots_.size() * 2;
    while (cap < 2 * cells) cap *= 2;
    std::vector<Slot> slots(cap);
    mask_ = cap - 1;
    for (const Slot& old : slots_) {
      if (old.key == kEmpty) continue;
      std::size_t s = slotHash(old.key, old.view) & mask_;
      while (slots[s].key != kEmpty) s = (s + 1) & mask_;
      slots[s] = old;
    }
    slots_.swap(slots);
  }
  struct Slot {
    std::uint64_t key = kEmpty;
    std::uint32_t number = 0;
    std::uint32_t view = 0;  // in the padding: still 16 bytes a slot
  };
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
};

struct NumberingInput {
  const PointCloud& cloud;
  const CompactIndices& indices;
  Eigen::Vector3d reference;
  double inverse_size;
  const std::vector<std::uint32_t>* view_begins;  // null or one capture: all capture 0
};

// Numbers the cells of points [lo, hi) in `table`, each point's into ids[k];
// stops early when cancelled.
void numberRange(const NumberingInput& r, std::size_t lo, std::size_t hi, FirstSeen& table, std::uint32_t* ids,
                 const Progress* progress) {
  // The voxels met lately, direct-mapped by a multiplicative hash of the key: a
  // scan line meets the voxels of the lines before it (a few hundred voxels
  // back, in any direction the sensor's rows run), and this table stays in the
  // cache where the hash table does not. Almost every miss is a new voxel.
  struct Recent {
    std::uint64_t key = kEmpty;
    std::uint32_t voxel = 0;
  };
  std::vector<Recent> recent(1 << 14);
  std::uint64_t lastKey = kEmpty;
  std::uint32_t lastVoxel = 0;
  const std::vector<std::uint32_t> none;
  const std::vector<std::uint32_t>& begins = r.view_begins ? *r.view_begins : none;
  // The capture of indices[lo], and where the next one starts.
  std::uint32_t view = 0;
  if (begins.size() > 1 && lo < hi) {
    const auto at = std::upper_bound(begins.begin(), begins.end(), r.indices[lo]);
    view = at == begins.begin() ? 0 : static_cast<std::uint32_t>(at - begins.begin() - 1);
  }
  auto nextViewAt = [&]() -> std::uint64_t { return view + 1 < begins.size() ? begins[view + 1] : kEmpty; };
  std::uint64_t viewEnd = nextViewAt();
  constexpr std::size_t kFirstBlock = 1 << 16;
  // A block of points' indices and keys at a time, computed in loops of their
  // own (the numbering loop then only compares keys: it is the serial part).
  constexpr std::size_t kBlock = 2048;
  std::uint32_t index[kBlock];
  std::uint64_t keys[kBlock];
  for (std::size_t b0 = lo; b0 < hi; b0 += kBlock) {
    if (((b0 - lo) & 0xfffff) < kBlock && progress && progress->isCancelled()) return;
    // The first block's voxels, scaled to the range, size the table once.
    if (b0 - lo == kFirstBlock) table.reserve(table.size() * (hi - lo) / kFirstBlock);
    const std::size_t count = std::min(kBlock, hi - b0);
    r.indices.decode(b0, count, index);
    for (std::size_t j = 0; j < count; ++j) {
      // The points lie in range (checkCellRange): rel / size + bias is
      // positive, so truncation is the floor, without a call to floor().
      const Eigen::Vector3d rel = (r.cloud.points[index[j]].cast<double>() - r.reference) * r.inverse_size;
      keys[j] = packCellKey(static_cast<std::uint64_t>(rel.x() + kCellKeyBias),
                            static_cast<std::uint64_t>(rel.y() + kCellKeyBias),
                            static_cast<std::uint64_t>(rel.z() + kCellKeyBias));
    }
    for (std::size_t j = 0; j < count; ++j) {
      if (index[j] >= viewEnd) {
        // A new capture: nothing met so far is one of its voxels.
        while (index[j] >= viewEnd) {
          ++view;
          viewEnd = nextViewAt();
        }
        lastKey = kEmpty;
        std::fill(recent.begin(), recent.end(), Recent{});
      }
      // Neighbouring pixels usually share a voxel: skip the hash for them.
      const std::uint64_t key = keys[j];
      if (key != lastKey) {
        lastKey = key;
        Recent& recentSlot = recent[(key * 0x9E3779B97F4A7C15ULL) >> 50];
        if (recentSlot.key != key) recentSlot = {key, table.insert(key, view)};
        lastVoxel = recentSlot.voxel;
      }
      ids[b0 + j] = lastVoxel;
    }
  }
}

// The numbers, in the whole list's order, of the cells range c met: a cell an
// earlier range met has the number it has there; the others follow the cells
// numbered so far, in the order range c met them.
std::vector<std::uint32_t> resolveRange(const std::vector<FirstSeen>& tables, std::size_t c,
                                        const std::vector<std::vector<std::uint32_t>>& global, VoxelNumbering& out) {
  constexpr std::uint32_t kNew = ~std::uint32_t(0);
  const FirstSeen& table = tables[c];
  std::vector<std::uint32_t> number(table.size(), kNew);
  const std::int64_t m = static_cast<std::int64_t>(table.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t j = 0; j < m; ++j)
    for (std::size_t s = 0; s < c; ++s) {
      const std::int64_t there = tables[s].find(table.keys[j], table.views[j]);
      if (there < 0) continue;
      number[j] = s == 0 ? static_cast<std::uint32_t>(there) : global[s][there];
      break;
    }
  for (std::int64_t j = 0; j < m; ++j)
    if (number[j] == kNew) {
      number[j] = static_cast<std::uint32_t>(out.keys.size());
      out.keys.push_back(table.keys[j]);
      out.views.push_back(table.views[j]);
    }
  return number;
}

}  // namespace

VoxelNumbering numberVoxels(const PointCloud& cloud, const CompactIndices& indices, const Eigen::Vector3d& reference,
                            double voxel_size, const std::vector<std::uint32_t>* view_begins,
                            const Progress* progress) {
  VoxelNumbering out;
  const std::size_t n = indices.size();
  out.point_voxel.resize(n);
  // One range of points a core, each numbered on its own; then each range's
  // cells are given the numbers the whole list in order gives them: a cell's
  // number is where the list first meets it, which is in the first range that
  // meets it. Ranges of 64 k points at least: below, merging costs more.
  const std::size_t ranges =
      std::clamp<std::size_t>(n / (std::size_t(1) << 16), 1, static_cast<std::size_t>(omp_get_max_threads()));
  std::vector<std::size_t> begin(ranges + 1);
  for (std::size_t c = 0; c <= ranges; ++c) begin[c] = n * c / ranges;
  std::vector<FirstSeen> tables(ranges);
  const NumberingInput range{cloud, indices, reference, 1.0 / voxel_size, view_begins};
  // The tables grow inside the parallel loop, and an exception may not leave
  // it (the program would end): an allocation that fails is thrown after it.
  std::vector<char> outOfMemory(ranges, 0);
#pragma omp parallel for schedule(static, 1)
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(ranges); ++c) try {
      numberRange(range, begin[c], begin[c + 1], tables[c], out.point_voxel.data(), progress);
    } catch (const std::bad_alloc&) {
      outOfMemory[c] = 1;
    }
  if (std::find(outOfMemory.begin(), outOfMemory.end(), 1) != outOfMemory.end()) throw std::bad_alloc();
  checkCancelled(progress);  // a range stopped early only when cancelled
  // Range 0's numbers are the whole list's; its table is still searched below
  // (find reads only its slots).
  out.keys = std::move(tables[0].keys);
  out.views = std::move(tables[0].views);
  std::vector<std::vector<std::uint32_t>> global(ranges);
  for (std::size_t c = 1; c < ranges; ++c) global[c] = resolveRange(tables, c, global, out);
#pragma omp parallel for schedule(static, 1)
  for (std::int64_t c = 1; c < static_cast<std::int64_t>(ranges); ++c)
    for (std::size_t k = begin[c]; k < begin[c + 1]; ++k) out.point_voxel[k] = global[c][out.point_voxel[k]];
  if (std::all_of(out.views.begin(), out.views.end(), [](std::uint32_t v) { return v == 0; }))
    std::vector<std::uint32_t>().swap(out.views);
  return out;
}

}  // namespace seamline::edges
