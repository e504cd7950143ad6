#include "edges/compact_indices.h"

#include <omp.h>

#include <algorithm>
#include <utility>

namespace seamline::edges {

namespace {
// Where a block's entries first leave the 16-bit range of its first value:
// the entry at which push_back moves the block aside (kBlock if none does).
std::size_t firstFarEntry(const std::uint32_t* block, std::size_t count) {
  for (std::size_t j = 0; j < count; ++j) {
    const std::int64_t d = std::int64_t(block[j]) - std::int64_t(block[0]);
    if (d < std::numeric_limits<std::int16_t>::min() || d > std::numeric_limits<std::int16_t>::max()) return j;
  }
  return CompactIndices::kBlock;
}
}  // namespace

CompactIndices CompactIndices::fromValues(std::vector<std::uint32_t> values) {
  CompactIndices out;
  const std::size_t n = values.size();
  const std::int64_t blocks = static_cast<std::int64_t>((n + kBlock - 1) / kBlock);
  std::vector<std::uint32_t> far(static_cast<std::size_t>(blocks));
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t begin = std::size_t(b) * kBlock;
    far[b] = static_cast<std::uint32_t>(firstFarEntry(values.data() + begin, std::min(kBlock, n - begin)));
  }
  // push_back's test where each block goes aside; the blocks before it are
  // whole, so the side's size needs only their count.
  out.first_.resize(static_cast<std::size_t>(blocks));
  std::size_t sideBlocks = 0;
  for (std::int64_t b = 0; b < blocks; ++b) {
    if (far[b] == kBlock) {
      out.first_[b] = values[std::size_t(b) * kBlock];
      continue;
    }
    const std::size_t side = sideBlocks * kBlock + far[b] + 1, before = std::size_t(b) * kBlock + far[b];
    if (tooMuchAside(side, before)) {
      std::vector<std::uint32_t>().swap(out.first_);
      out.plain_ = std::move(values);
      out.wide_ = true;
      return out;
    }
    out.first_[b] = kSide | static_cast<std::uint32_t>(sideBlocks++);
  }
  out.delta_.resize(n);
  // Only the last block may be short, and the side holds only what it has.
  std::size_t sideSize = sideBlocks * kBlock;
  if (blocks > 0 && (out.first_.back() & kSide)) sideSize -= std::size_t(blocks) * kBlock - n;
  out.side_.resize(sideSize);
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t begin = std::size_t(b) * kBlock, end = std::min(n, begin + kBlock);
    const std::uint32_t first = out.first_[b];
    if (first & kSide) {
      const std::size_t at = std::size_t(first & ~kSide) << kBlockBits;
      for (std::size_t k = begin; k < end; ++k) {
        out.side_[at + k - begin] = values[k];
        out.delta_[k] = 0;
      }
    } else {
      for (std::size_t k = begin; k < end; ++k)
        out.delta_[k] = static_cast<std::int16_t>(std::int64_t(values[k]) - std::int64_t(first));
    }
  }
  return out;
}

}  // namespace seamline::edges
