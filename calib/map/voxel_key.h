// Integer cell coordinates of points in a cubic grid, packed into one 64-bit key.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace roadcalib {

// 21 bits per axis: +-1M cells, e.g. +-40 km at 4 cm.
inline std::uint64_t VoxelKey(const Eigen::Vector3i& cell) {
  constexpr std::int64_t kOffset = 1 << 20;
  const auto part = [](int c) { return static_cast<std::uint64_t>(c + kOffset) & 0x1fffffULL; };
  return (part(cell.x()) << 42) | (part(cell.y()) << 21) | part(cell.z());
}

inline Eigen::Vector3i VoxelCell(const Eigen::Vector3f& p, float inverse_size) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() * inverse_size)),
                         static_cast<int>(std::floor(p.y() * inverse_size)),
                         static_cast<int>(std::floor(p.z() * inverse_size)));
}

}  // namespace roadcalib
