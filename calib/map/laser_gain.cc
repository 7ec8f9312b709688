#include "calib/map/laser_gain.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "calib/map/voxel_key.h"

namespace roadcalib {
namespace {

float Median(std::vector<float> values) {
  const auto k = static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<std::size_t>(k)];
}

// Which points lie within `band` of some path sample: a hash grid of the samples, cell = band.
std::vector<bool> NearPath(const std::vector<Eigen::Vector3f>& points,
                           const std::vector<Eigen::Vector3f>& path, double band) {
  const auto inverse = static_cast<float>(1.0 / band);
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3f>> cells;
  for (const Eigen::Vector3f& p : path) cells[VoxelKey(VoxelCell(p, inverse))].push_back(p);
  const auto band2 = static_cast<float>(band * band);
  std::vector<bool> near(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3i c = VoxelCell(points[i], inverse);
    for (int dx = -1; dx <= 1 && !near[i]; ++dx) {
      for (int dy = -1; dy <= 1 && !near[i]; ++dy) {
        for (int dz = -1; dz <= 1 && !near[i]; ++dz) {
          const auto found = cells.find(VoxelKey(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == cells.end()) continue;
          for (const Eigen::Vector3f& s : found->second) {
            if ((s - points[i]).squaredNorm() <= band2) {
              near[i] = true;
              break;
            }
          }
        }
      }
    }
  }
  return near;
}

}  // namespace

LaserGainStats NormaliseLaserGains(const LaserGainOptions& options,
                                   const std::vector<Eigen::Vector3f>& points_world,
                                   const std::vector<std::uint8_t>& lidar,
                                   const std::vector<std::uint16_t>& laser,
                                   const std::vector<Eigen::Vector3f>& path_world,
                                   std::vector<float>* intensity) {
  LaserGainStats stats;
  if (!options.enabled || laser.size() != points_world.size() || path_world.empty()) return stats;
  const std::vector<bool> near = NearPath(points_world, path_world, options.path_band_m);
  // Road samples per (LiDAR, laser) and per LiDAR.
  const auto key = [&](std::size_t i) { return (static_cast<std::uint32_t>(lidar[i]) << 16) | laser[i]; };
  std::map<std::uint32_t, std::vector<float>> per_laser;
  std::map<std::uint8_t, std::vector<float>> per_lidar;
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    per_laser[key(i)];
    if (!near[i]) continue;
    per_laser[key(i)].push_back((*intensity)[i]);
    per_lidar[lidar[i]].push_back((*intensity)[i]);
  }
  stats.lasers = per_laser.size();
  std::map<std::uint8_t, float> lidar_median;
  for (auto& [l, values] : per_lidar) lidar_median[l] = Median(std::move(values));
  // Each laser's gain; lasers without enough samples keep theirs.
  std::unordered_map<std::uint32_t, float> gain;
  for (auto& [k, values] : per_laser) {
    if (values.size() < static_cast<std::size_t>(options.min_points)) continue;
    const float own = Median(std::move(values));
    const float all = lidar_median[static_cast<std::uint8_t>(k >> 16)];
    if (!(own > 1e-6F) || !(all > 1e-6F)) continue;
    gain[k] = all / own;
    ++stats.normalised;
  }
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    const auto found = gain.find(key(i));
    if (found != gain.end()) (*intensity)[i] *= found->second;
  }
  return stats;
}

}  // namespace roadcalib
