// Per-laser intensity normalisation: each laser of a multi-beam LiDAR has its own gain, and each
// sweeps the road at its own range and incidence angle, so an accumulated road shows one streak
// per laser, often stronger than its markings. Over the road near the path, mostly asphalt for
// every laser, each laser's intensities are scaled so that their median is the median of all its
// LiDAR's lasers together (a median: robust to the few bright marking points); every point of
// that laser, road or not, gets the same scale. A gain alone, not a gain and an offset: the lasers
// see different mixes of the road (the nearest only the lane under the vehicle, the farthest the
// verges too), and matching their spreads as well would stretch the uniform ones' noise.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace roadcalib {

struct LaserGainOptions {
  bool enabled = true;
  double path_band_m = 5.0;  // points this close (3D) to the path are the road sample
  int min_points = 200;      // lasers with fewer road samples keep their intensities
  bool Check() const { return path_band_m > 0 && min_points >= 10; }
};

struct LaserGainStats {
  std::size_t lasers = 0;      // (LiDAR, laser) pairs seen
  std::size_t normalised = 0;  // of them, those mapped
};

// intensity: one per point, changed in place; lidar and laser: one per point (laser may be empty:
// nothing is done); path_world: the vehicle's positions along the map's stretch, densely sampled.
LaserGainStats NormaliseLaserGains(const LaserGainOptions& options,
                                   const std::vector<Eigen::Vector3f>& points_world,
                                   const std::vector<std::uint8_t>& lidar,
                                   const std::vector<std::uint16_t>& laser,
                                   const std::vector<Eigen::Vector3f>& path_world,
                                   std::vector<float>* intensity);

}  // namespace roadcalib
