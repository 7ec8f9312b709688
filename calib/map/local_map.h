// The local map: every LiDAR's scans accumulated into the world frame with the trajectory
// (paper eq. 1-3), within a distance window around the chosen images, as oriented discs ready to
// render (paper eq. 4-6 render it into a camera).
#pragma once

#include <cstddef>
#include <vector>

#include "calib/io/drive.h"
#include "calib/map/free_space_filter.h"
#include "calib/map/laser_gain.h"
#include "calib/map/road_levelling.h"
#include "calib/map/scan_registration.h"
#include "calib/map/surface_discs.h"
#include "render/common/progress.h"
#include "render/map/point_map.h"

namespace roadcalib {

struct LocalMapOptions {
  // The paper accumulates about 80 m. The camera looks ahead and the LiDARs beside and behind, so
  // the road an image shows is mapped by scans taken after it: most of the window lies ahead.
  double window_behind_m = 20.0;  // path distance before an image whose scans are used
  double window_ahead_m = 60.0;   // ... and after it
  double min_range_m = 2.0;       // points nearer the LiDAR (the vehicle itself) are dropped
  double max_range_m = 60.0;
  bool deskew = true;             // move each point with the pose at its own time, when known
  double voxel_m = 0.0;           // > 0: one averaged point per voxel of this size
  bool normalise_intensity = true;  // per LiDAR: its 1st..99th percentile to 0..1
  FreeSpaceOptions free_space;    // removes what other sweeps see through (moving objects)
  LaserGainOptions laser_gain;    // per laser: its road intensities onto its LiDAR's
  // The odometry put into the LiDAR's frame by registering the scans (calib/map/scan_registration.h);
  // applied to the drive before the map is built, by whoever builds it from a drive.
  ScanRegistrationOptions registration;
  // The odometry levelled on the road seen by every scan (calib/map/road_levelling.h); applied
  // after the registration, in the same way.
  RoadLevellingOptions levelling;
  // > 0: each point's intensity the mean of the points within this radius, over all sweeps
  // (calib/map/intensity_smoothing.h); 0: each point keeps its own return's.
  double intensity_radius_m = 0.0;
  SurfaceDiscOptions discs;
  bool Check() const;
};

struct LidarIntensityScale {  // what normalisation did to one LiDAR's intensities
  float low = 0.0F;   // mapped to 0
  float high = 1.0F;  // mapped to 1
};

struct LocalMap {
  PointMap points;               // world frame
  std::size_t scans_used = 0;
  std::size_t points_read = 0;   // before range filtering and voxel down-sampling
  std::size_t points_outside_poses = 0;  // taken where the trajectory does not reach: left out
  std::vector<LidarIntensityScale> intensity_scales;  // one per LiDAR
  double window_start_m = 0.0;   // the path-distance window(s) covered, from the trajectory start
  double window_end_m = 0.0;
  FreeSpaceStats free_space;     // the moving objects' points removed
  LaserGainStats laser_gain;     // the lasers whose intensities were mapped
  SurfaceDiscStats surface;      // the snapping, and the markings' relief it kept
};

// Builds the map around the images taken at `image_times_s` (the union of their windows). Scans
// are read in parallel; the result does not depend on the thread schedule. Throws InputError for
// unreadable scans; points taken outside the trajectory are left out and counted.
LocalMap BuildLocalMap(const Drive& drive, const std::vector<double>& image_times_s,
                       const LocalMapOptions& options, const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
