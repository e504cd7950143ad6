#pragma once
// The voxel of every point of a voxel grid, in 2 bytes a point where the data
// allow it, 4 where they do not.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace seamline::edges {

// Voxels are numbered in point order, and a scan's neighbouring points share
// voxels or have voxels numbered a few hundred apart (a row meets the voxels of
// the rows before it). So each block of kBlock points stores its first voxel,
// and each point its difference from it in 16 bits: 20 MB instead of 40 at
// 10 M points. A cloud in no scan order (a block whose voxels lie further
// apart) is stored plainly, 4 bytes a point, from then on.
class PointVoxels {
 public:
  static constexpr std::size_t kBlockBits = 8;
  static constexpr std::size_t kBlock = std::size_t(1) << kBlockBits;

  // Room for `count` points, written in order by push_back.
  void reserve(std::size_t count) {
    delta_.reserve(count);
    first_.reserve(count / kBlock + 1);
  }
  void push_back(std::uint32_t voxel) {
    if (wide_) {
      plain_.push_back(voxel);
      return;
    }
    const std::size_t k = delta_.size();
    if ((k & (kBlock - 1)) == 0) first_.push_back(voxel);
    const std::int64_t d = std::int64_t(voxel) - std::int64_t(first_.back());
    if (d < std::numeric_limits<std::int16_t>::min() || d > std::numeric_limits<std::int16_t>::max()) {
      widen();
      plain_.push_back(voxel);
      return;
    }
    delta_.push_back(static_cast<std::int16_t>(d));
  }
  std::uint32_t operator[](std::size_t k) const {
    return wide_ ? plain_[k] : static_cast<std::uint32_t>(std::int64_t(first_[k >> kBlockBits]) + delta_[k]);
  }
  std::size_t size() const { return wide_ ? plain_.size() : delta_.size(); }
  // Whether the 2-byte form holds (for the tests).
  bool compact() const { return !wide_; }

 private:
  void widen() {
    std::vector<std::uint32_t> plain;
    plain.reserve(delta_.capacity());
    for (std::size_t k = 0; k < delta_.size(); ++k) plain.push_back((*this)[k]);
    plain_.swap(plain);
    wide_ = true;
    std::vector<std::int16_t>().swap(delta_);
    std::vector<std::uint32_t>().swap(first_);
  }

  std::vector<std::int16_t> delta_;   // per point: its voxel minus its block's first
  std::vector<std::uint32_t> first_;  // per block: the voxel of its first point
  std::vector<std::uint32_t> plain_;  // per point, once wide_
  bool wide_ = false;
};

}  // namespace seamline::edges
