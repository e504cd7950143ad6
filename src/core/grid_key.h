#pragma once
// The key of the cubic cell of side `size` holding q (offset by dx, dy, dz
// cells): 21 bits per axis, +-1M cells, for the hash grids of several modules.
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace seamline {

// What is added to each axis's cell number before it is packed.
constexpr int kCellKeyBias = 1 << 20;

// Three cell numbers, biased by 2^20 and each taken modulo 2^21, packed x
// highest: the key order is the (x, y, z) order of the cells.
inline std::uint64_t packCellKey(std::uint64_t fx, std::uint64_t fy, std::uint64_t fz) {
  return ((fx & 0x1fffff) << 42) | ((fy & 0x1fffff) << 21) | (fz & 0x1fffff);
}

// The biased cell number along `axis` (0 x, 1 y, 2 z) of a packed key.
inline std::uint64_t cellKeyField(std::uint64_t key, int axis) { return (key >> (42 - 21 * axis)) & 0x1fffff; }

// Spreads a packed key over all 64 bits (MurmurHash3's finaliser, two rounds):
// neighbouring cells' keys differ in a few low bits of a field, and open
// addressing on the low bits would cluster them.
inline std::uint64_t mixCellKey(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdULL;
  k ^= k >> 33;
  return k;
}

inline std::uint64_t cellKey(const Eigen::Vector3d& q, double size, int dx = 0, int dy = 0, int dz = 0) {
  auto axis = [size](double x, int d) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / size)) + d + kCellKeyBias);
  };
  return packCellKey(axis(q.x(), dx), axis(q.y(), dy), axis(q.z(), dz));
}

}  // namespace seamline
