#pragma once
// A list of 32-bit indices in 2 bytes each where neighbours are close, 4 where
// they are not: the pass-through's kept points and each point's voxel.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <vector>

namespace seamline::edges {

// Each block of kBlock entries stores its first value, and each entry its
// difference from it in 16 bits. The kept points of a scan ascend with gaps of
// a few (NaN pixels, a pass-through box's row ends); a scan's voxels are
// numbered in point order, and neighbouring points share voxels or have voxels
// numbered a few hundred apart. So 10 M points take 20 MB instead of 40 for
// each list. A block whose entries lie further apart (the jump between two
// regions a pass-through box keeps) is stored plainly on the side; when more
// than one block in eight is (a cloud in no scan order), the whole list is
// stored plainly, 4 bytes an entry, from then on. Values stay below 2^31.
class CompactIndices {
 public:
  static constexpr std::size_t kBlockBits = 8;
  static constexpr std::size_t kBlock = std::size_t(1) << kBlockBits;

  CompactIndices() = default;
  // Implicit, so that a plain list can be given where one of these is asked
  // for (tests, small inputs): it is copied.
  CompactIndices(const std::vector<std::uint32_t>& values) {  // NOLINT(google-explicit-constructor)
    reserve(values.size());
    for (std::uint32_t v : values) push_back(v);
  }

  // The list of `values`, built on all cores: the same entries, compact or
  // plain as appending them one by one would leave it.
  static CompactIndices fromValues(std::vector<std::uint32_t> values);

  // Room for `count` entries, appended by push_back.
  void reserve(std::size_t count) {
    if (wide_) {
      plain_.reserve(count);
      return;
    }
    delta_.reserve(count);
    first_.reserve(count / kBlock + 1);
  }
  // Gives back a reserve that went mostly unused (not a few percent: that copy
  // would cost more than it frees).
  void shrinkUnused() {
    if (delta_.size() < delta_.capacity() * 9 / 10) delta_.shrink_to_fit();
    if (plain_.size() < plain_.capacity() * 9 / 10) plain_.shrink_to_fit();
  }
  void push_back(std::uint32_t value) {
    if (wide_) {
      plain_.push_back(value);
      return;
    }
    const std::size_t k = delta_.size();
    if ((k & (kBlock - 1)) == 0) first_.push_back(value);
    std::uint32_t& first = first_.back();
    const std::int64_t d = std::int64_t(value) - std::int64_t(first);
    if (first & kSide) {
      side_.push_back(value);
    } else if (d < std::numeric_limits<std::int16_t>::min() || d > std::numeric_limits<std::int16_t>::max()) {
      // This block goes to the side, with its entries so far.
      const std::size_t at = side_.size();
      for (std::size_t j = k & ~(kBlock - 1); j < k; ++j) side_.push_back((*this)[j]);
      side_.push_back(value);
      first = kSide | static_cast<std::uint32_t>(at >> kBlockBits);
      if (tooMuchAside(side_.size(), delta_.size())) return widen(), void();
    }
    delta_.push_back(static_cast<std::int16_t>(first & kSide ? 0 : d));
  }
  std::uint32_t operator[](std::size_t k) const {
    if (wide_) return plain_[k];
    const std::uint32_t first = first_[k >> kBlockBits];
    if (first & kSide) return side_[(std::size_t(first & ~kSide) << kBlockBits) + (k & (kBlock - 1))];
    return static_cast<std::uint32_t>(std::int64_t(first) + delta_[k]);
  }
  // Entries [begin, begin + count) into out: a loop over a block's deltas,
  // not a test of the form for each.
  void decode(std::size_t begin, std::size_t count, std::uint32_t* out) const {
    if (wide_) {
      std::copy(plain_.begin() + begin, plain_.begin() + begin + count, out);
      return;
    }
    for (std::size_t k = begin, end = begin + count; k < end;) {
      const std::size_t blockEnd = std::min(end, ((k >> kBlockBits) + 1) << kBlockBits);
      const std::uint32_t first = first_[k >> kBlockBits];
      if (first & kSide) {
        const std::uint32_t* side = side_.data() + (std::size_t(first & ~kSide) << kBlockBits);
        for (; k < blockEnd; ++k) *out++ = side[k & (kBlock - 1)];
      } else {
        for (; k < blockEnd; ++k) *out++ = static_cast<std::uint32_t>(std::int64_t(first) + delta_[k]);
      }
    }
  }
  // f(k, entry k) for k in [begin, end), decoded a block at a time.
  template <typename F> void forEach(std::size_t begin, std::size_t end, F&& f) const {
    std::uint32_t value[kBlock];
    for (std::size_t k0 = begin; k0 < end; k0 += kBlock) {
      const std::size_t count = std::min(kBlock, end - k0);
      decode(k0, count, value);
      for (std::size_t j = 0; j < count; ++j) f(k0 + j, value[j]);
    }
  }
  std::size_t size() const { return wide_ ? plain_.size() : delta_.size(); }
  // The heap memory the list holds (its capacity, not only its size).
  std::size_t memoryBytes() const {
    return delta_.capacity() * sizeof(std::int16_t) +
           (first_.capacity() + side_.capacity() + plain_.capacity()) * sizeof(std::uint32_t);
  }
  bool empty() const { return size() == 0; }
  std::uint32_t front() const { return (*this)[0]; }
  std::uint32_t back() const { return (*this)[size() - 1]; }
  // Whether the 2-byte form holds, and how many of its blocks are on the side (the tests).
  bool compact() const { return !wide_; }
  std::size_t sideBlocks() const { return (side_.size() + kBlock - 1) / kBlock; }
  // Bytes held (the benchmarks).
  std::size_t bytes() const {
    return delta_.capacity() * sizeof(std::int16_t) +
           (first_.capacity() + side_.capacity() + plain_.capacity()) * sizeof(std::uint32_t);
  }
  std::vector<std::uint32_t> toVector() const { return std::vector<std::uint32_t>(begin(), end()); }
  friend bool operator==(const CompactIndices& a, const CompactIndices& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a[k] != b[k]) return false;
    return true;
  }
  friend bool operator!=(const CompactIndices& a, const CompactIndices& b) { return !(a == b); }

  // Random access to the values (for std::lower_bound and range-for).
  class const_iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = std::uint32_t;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = std::uint32_t;
    const_iterator() = default;
    const_iterator(const CompactIndices* list, std::size_t k) : list_(list), k_(k) {}
    std::uint32_t operator*() const { return (*list_)[k_]; }
    std::uint32_t operator[](difference_type n) const { return (*list_)[k_ + static_cast<std::size_t>(n)]; }
    const_iterator& operator++() { return ++k_, *this; }
    const_iterator& operator--() { return --k_, *this; }
    const_iterator operator++(int) { return {list_, k_++}; }
    const_iterator operator--(int) { return {list_, k_--}; }
    const_iterator& operator+=(difference_type n) { return k_ += static_cast<std::size_t>(n), *this; }
    const_iterator& operator-=(difference_type n) { return k_ -= static_cast<std::size_t>(n), *this; }
    friend const_iterator operator+(const_iterator i, difference_type n) { return i += n; }
    friend const_iterator operator+(difference_type n, const_iterator i) { return i += n; }
    friend const_iterator operator-(const_iterator i, difference_type n) { return i -= n; }
    friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
      return static_cast<difference_type>(a.k_) - static_cast<difference_type>(b.k_);
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) { return a.k_ == b.k_; }
    friend bool operator!=(const const_iterator& a, const const_iterator& b) { return a.k_ != b.k_; }
    friend bool operator<(const const_iterator& a, const const_iterator& b) { return a.k_ < b.k_; }
    friend bool operator>(const const_iterator& a, const const_iterator& b) { return a.k_ > b.k_; }
    friend bool operator<=(const const_iterator& a, const const_iterator& b) { return a.k_ <= b.k_; }
    friend bool operator>=(const const_iterator& a, const const_iterator& b) { return a.k_ >= b.k_; }

   private:
    const CompactIndices* list_ = nullptr;
    std::size_t k_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

 private:
  static constexpr std::uint32_t kSide = std::uint32_t(1) << 31;  // in first_: the block is side_'s nth

  // Whether the list goes plain when a block has just gone aside: the side then
  // holds `side` entries (over 16 blocks' worth), more than an eighth of the
  // `before` entries ahead of the one being added.
  static bool tooMuchAside(std::size_t side, std::size_t before) { return side / kBlock > 16 && side > before / 8; }

  // Everything plainly from now on: the entries so far and the one being added
  // (the last of side_).
  void widen() {
    std::vector<std::uint32_t> plain;
    plain.reserve(delta_.capacity());
    const std::size_t n = delta_.size() + 1;  // the entry being added is in side_ already
    for (std::size_t k = 0; k + 1 < n; ++k) plain.push_back((*this)[k]);
    plain.push_back(side_.back());
    plain_.swap(plain);
    wide_ = true;
    std::vector<std::int16_t>().swap(delta_);
    std::vector<std::uint32_t>().swap(first_);
    std::vector<std::uint32_t>().swap(side_);
  }

  std::vector<std::int16_t> delta_;   // per entry: its value minus its block's first
  std::vector<std::uint32_t> first_;  // per block: the value of its first entry, or kSide | its place in side_
  std::vector<std::uint32_t> side_;   // the blocks whose entries lie too far apart, kBlock entries each
  std::vector<std::uint32_t> plain_;  // per entry, once wide_
  bool wide_ = false;
};

}  // namespace seamline::edges
