#include "calib/map/intensity_smoothing.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "calib/map/voxel_key.h"

namespace roadcalib {

void SmoothIntensities(double radius_m, const std::vector<Eigen::Vector3f>& points,
                       std::vector<float>* intensity) {
  if (!(radius_m > 0.0) || points.empty()) return;
  // Points sorted by cell (cell = radius): each cell's points are one contiguous run.
  const auto inverse = static_cast<float>(1.0 / radius_m);
  std::vector<std::uint64_t> key(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) key[i] = VoxelKey(VoxelCell(points[i], inverse));
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0U);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  std::vector<std::uint64_t> sorted_key(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted_key[k] = key[order[k]];
  const auto radius2 = static_cast<float>(radius_m * radius_m);
  std::vector<float> smoothed(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 8192),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const Eigen::Vector3i c = VoxelCell(points[i], inverse);
      double sum = 0.0;
      int count = 0;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const std::uint64_t k = VoxelKey(c + Eigen::Vector3i(dx, dy, dz));
            auto it = std::lower_bound(sorted_key.begin(), sorted_key.end(), k);
            for (; it != sorted_key.end() && *it == k; ++it) {
              const std::uint32_t j = order[static_cast<std::size_t>(it - sorted_key.begin())];
              if ((points[j] - points[i]).squaredNorm() > radius2) continue;
              sum += (*intensity)[j];
              ++count;
            }
          }
        }
      }
      smoothed[i] = static_cast<float>(sum / count);
    }
  });
  *intensity = std::move(smoothed);
}

}  // namespace roadcalib
