// Per-laser intensity normalisation: each laser of a multi-beam LiDAR has its own gain, and each
// sweeps the road at its own range and incidence angle, so an accumulated road shows one streak
// per laser, often stronger than its markings. The gains come from co-observation: over the
// road near the path, cut into small cells, each laser's mean intensity in a cell is compared
// with the mean of all lasers that saw that cell, in other sweeps; a laser's gain is the median
// of those ratios over its cells (a few iterations, the gains' median kept at 1). Paint and
// asphalt cancel in each ratio, so a laser that happens to sweep more paint (a crosswalk) is not
// dimmed, as matching each laser's own median would do. Every point of that laser, road or not,
// gets the same gain. A gain alone, not a gain and an offset: matching the lasers' spreads as
// well stretched the noise of those that see only uniform asphalt.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace roadcalib {

struct LaserGainOptions {
  bool enabled = true;
  double path_band_m = 5.0;  // points this close (3D) to the path are the road sample
  double cell_m = 0.25;      // lasers are compared where they saw the same cell of this size
  int min_cells = 20;        // lasers seen in fewer shared cells keep their intensities
  // Gains are kept within 1/max_gain..max_gain: a far laser meets the road at grazing incidence
  // and returns little, and a large gain lifts its noise and whatever else it sees (walls,
  // trees) above the paint of the near lasers once the LiDAR's range is normalised.
  double max_gain = 1.5;
  bool Check() const { return path_band_m > 0 && cell_m > 0 && min_cells >= 1 && max_gain >= 1; }
};

struct LaserGainStats {
  std::size_t lasers = 0;      // (LiDAR, laser) pairs seen
  std::size_t normalised = 0;  // of them, those mapped
  double gain_low = 1.0;       // the 5th and 95th percentile of their gains
  double gain_high = 1.0;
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
