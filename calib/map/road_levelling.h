// Levels the odometry on the road: a height and a tilt for every scan, so that the road each
// scan sees agrees with the road its neighbours see.
//
// The camera looks 5-40 m ahead at road that the LiDAR (behind, beside) maps one to five seconds
// later, and the odometry bridges that lag. A GNSS/INS wanders by a centimetre or more in height
// over seconds; every such centimetre between the image and the sweeps of its road lifts or
// lowers the map where the camera looks, and the calibration's height and pitch follow it. The
// road is seen by every sweep, and a piece of road by twenty sweeps one after another, so the
// heights and tilts of the sweeps relative to each other are measured well: the same cell of
// road must have the same height in every sweep that sees it.
//
// What the road cannot tell apart from the odometry: a height that grows with the distance
// driven. A scanner whose elevations are all a little low (KITTI's HDL-64E, by about 0.2 deg)
// and a LiDAR mounted pitched both make each sweep see the road behind it lower the farther it
// is, so that the sweeps of one cell disagree by an amount proportional to how far apart they
// were taken, as a vertical drift of the odometry would. So the correction keeps the odometry's
// own trend: its linear part over the distance driven is removed, as are its mean tilts (a
// mounting's pitch and roll are the scan registration's, calib/map/scan_registration.h).
//
// The solution is linear: unknowns (dz, slope along, slope across) per scan, one equation per
// cell seen by a pair of scans, a smoothness term between consecutive scans (the odometry's
// short-term accuracy), a weak pull to zero; a sparse least-squares problem.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "calib/io/drive.h"
#include "render/common/progress.h"

namespace roadcalib {

struct RoadLevellingOptions {
  bool enabled = true;
  double cell_m = 0.5;             // the road is compared per cell of this size (world x, y)
  double min_range_m = 3.0;        // the vehicle itself
  double max_range_m = 25.0;       // farther, the road is sparse and grazing
  double half_width_m = 4.0;       // road within this of the vehicle's path, across
  double band_m = 0.06;            // a scan's road: within this of its fitted road plane
  int min_points_per_cell = 2;
  std::vector<int> gaps_scans = {1, 3, 9};  // each scan is compared with the scans this much later
  int min_common_cells = 30;       // fewer: the pair says nothing
  double max_cell_residual_m = 0.08;  // cells farther from the pair's median: not the same surface
  // Between consecutive scans: the change of the height (loose: a height error may grow at a
  // steady rate), the change of that rate (the odometry's 0.1 s accuracy), of the tilts.
  double smoothness_m = 0.02;
  double bend_m = 0.001;
  double smoothness_rad = 3e-4;
  double prior_m = 0.2;            // the pull to zero that fixes what nothing else does
  double prior_rad = 5e-4;        // tilts: an INS holds its attitude to a few hundredths of a degree
  // Applied only when the scans' road disagreement (spread_before_m) shrinks below this fraction
  // of itself.
  double min_gain = 0.9;
  bool Check() const;
};

struct RoadLevellingReport {
  std::size_t lidar_index = 0;
  std::size_t scans = 0;       // with a road
  std::size_t pairs = 0;       // compared
  std::size_t pairs_used = 0;  // with enough common road
  bool applied = false;        // false: too few pairs, or the map would not be sharper
  std::vector<double> times_s;  // per scan with a road
  // Per scan: the height change (m, world up) at its LiDAR, and the tilts (rad) of the change
  // along the vehicle's heading and across it (+: rising ahead, rising to the left).
  std::vector<Eigen::Vector3d> corrections;
  double rms_height_m = 0.0;   // of the corrections
  double max_height_m = 0.0;
  double max_tilt_deg = 0.0;
  // The LiDAR's cone found with them: each return's height off by tan(cone) x its range (a
  // scanner's elevations all low by that angle, or, seen behind it, a LiDAR pitched by it; +:
  // the farther, the higher). Reported, not corrected.
  double cone_deg = 0.0;
  // The road's disagreement between scans gaps_scans.back() apart: the median over their cells
  // of |height difference|, with the odometry as it was and as levelled.
  double spread_before_m = 0.0;
  double spread_after_m = 0.0;
  std::string message;         // why it was not applied, when it was not
};

// Levels the drive's trajectory on the road seen by LiDAR `lidar_index` (its scans as the drive
// loads them: cropped when it crops). Throws std::invalid_argument on invalid options.
RoadLevellingReport LevelOnRoad(const Drive& drive, std::size_t lidar_index,
                                const RoadLevellingOptions& options,
                                const ProgressCallback& progress = {});

// The drive with every pose of its trajectory moved by the correction at its time (interpolated
// between the scans', the ends held): raised by dz and turned about the LiDAR's position by the
// tilts. Unchanged when the report was not applied.
Drive WithLevelledTrajectory(const Drive& drive, const RoadLevellingReport& report);

}  // namespace roadcalib
