#pragma once
// The key of the cubic cell of side `size` holding q (offset by dx, dy, dz
// cells): 21 bits per axis, +-1M cells, for the hash grids of several modules.
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace seamline {

inline std::uint64_t cellKey(const Eigen::Vector3d& q, double size, int dx = 0, int dy = 0, int dz = 0) {
  auto axis = [size](double x, int d) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / size)) + d + (1 << 20)) & 0x1fffff;
  };
  return (axis(q.x(), dx) << 42) | (axis(q.y(), dy) << 21) | axis(q.z(), dz);
}

}  // namespace seamline
