#include "calib/map/laser_gain.h"

#include <algorithm>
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
  // Each laser (a LiDAR's laser id) a dense index.
  const auto key = [&](std::size_t i) {
    return (static_cast<std::uint32_t>(lidar[i]) << 16) | laser[i];
  };
  std::unordered_map<std::uint32_t, std::uint32_t> laser_index;
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    laser_index.emplace(key(i), static_cast<std::uint32_t>(laser_index.size()));
  }
  stats.lasers = laser_index.size();
  // Per cell of the road near the path, each laser's mean intensity there.
  const auto inverse = static_cast<float>(1.0 / options.cell_m);
  std::unordered_map<std::uint64_t, std::uint32_t> cell_index;
  struct Sample {
    std::uint32_t cell;
    std::uint32_t laser;
    float intensity;
  };
  std::vector<Sample> samples;
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    if (!near[i]) continue;
    const auto [it, inserted] = cell_index.emplace(
        VoxelKey(VoxelCell(points_world[i], inverse)), static_cast<std::uint32_t>(cell_index.size()));
    samples.push_back({it->second, laser_index[key(i)], (*intensity)[i]});
  }
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.laser < b.laser;
  });
  struct Seen {  // one laser's mean in one cell
    std::uint32_t cell;
    std::uint32_t laser;
    float mean;
  };
  std::vector<Seen> seen;
  for (std::size_t a = 0; a < samples.size();) {
    std::size_t b = a;
    double sum = 0.0;
    while (b < samples.size() && samples[b].cell == samples[a].cell &&
           samples[b].laser == samples[a].laser) {
      sum += samples[b].intensity;
      ++b;
    }
    if (b - a >= 2 && sum > 0.0) {
      seen.push_back({samples[a].cell, samples[a].laser, static_cast<float>(sum / (b - a))});
    }
    a = b;
  }
  // Gains from the cells two or more lasers saw: each laser's gain is the median, over its
  // cells, of the cell's mean (over its lasers, corrected) against its own mean there. Paint and
  // asphalt cancel in each ratio, so a laser that happens to sweep more paint is not dimmed.
  std::vector<double> gain(laser_index.size(), 1.0);
  constexpr int kIterations = 4;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    std::vector<std::vector<float>> ratios(laser_index.size());
    for (std::size_t a = 0; a < seen.size();) {
      std::size_t b = a;
      double sum = 0.0;
      while (b < seen.size() && seen[b].cell == seen[a].cell) {
        sum += gain[seen[b].laser] * seen[b].mean;
        ++b;
      }
      if (b - a >= 2) {
        const double cell_mean = sum / static_cast<double>(b - a);
        for (std::size_t k = a; k < b; ++k) {
          ratios[seen[k].laser].push_back(static_cast<float>(cell_mean / seen[k].mean));
        }
      }
      a = b;
    }
    std::vector<double> next(laser_index.size(), 1.0);
    std::vector<bool> measured(laser_index.size(), false);
    std::vector<float> all;
    for (std::size_t l = 0; l < ratios.size(); ++l) {
      if (ratios[l].size() < static_cast<std::size_t>(options.min_cells)) continue;
      measured[l] = true;
      next[l] = Median(std::move(ratios[l]));
      all.push_back(static_cast<float>(next[l]));
    }
    // The gains' median is 1: the lasers agree with each other, their LiDAR's scale unchanged.
    const double scale = all.empty() ? 1.0 : Median(all);
    stats.normalised = all.size();
    for (std::size_t l = 0; l < next.size(); ++l) {
      if (measured[l]) next[l] = std::clamp(next[l] / scale, 1.0 / options.max_gain, options.max_gain);
    }
    if (iteration + 1 == kIterations && !all.empty()) {  // the gains as applied
      std::vector<double> applied;
      for (std::size_t l = 0; l < next.size(); ++l) {
        if (measured[l]) applied.push_back(next[l]);
      }
      std::sort(applied.begin(), applied.end());
      stats.gain_low = applied[applied.size() * 5 / 100];
      stats.gain_high = applied[applied.size() * 95 / 100];
    }
    gain = std::move(next);
  }
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    (*intensity)[i] = static_cast<float>(gain[laser_index[key(i)]] * (*intensity)[i]);
  }
  return stats;
}

}  // namespace roadcalib
