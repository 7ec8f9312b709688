// The odometry as the map's options refine it before the map is built: the scans registered to
// each other (calib/map/scan_registration.h), then the trajectory levelled on the road
// (calib/map/road_levelling.h). The calibration, the QA renders and the report's figures all
// build their maps from the drive this returns, so that they show the same map.
#pragma once

#include <optional>

#include "calib/io/drive.h"
#include "calib/map/local_map.h"
#include "render/common/progress.h"

namespace roadcalib {

struct OdometryRefinement {
  Drive drive;  // the drive with its trajectory refined (a copy of the input when nothing is on)
  std::optional<ScanRegistrationReport> registration;  // when options.registration.enabled
  std::optional<RoadLevellingReport> levelling;        // when options.levelling.enabled
  double registration_s = 0.0;                         // wall time of each
  double levelling_s = 0.0;
};

// Refines the odometry with LiDAR 0's scans; a drive without LiDARs is returned as it is.
OdometryRefinement RefineOdometry(const Drive& drive, const LocalMapOptions& options,
                                  const ProgressCallback& progress = {});

}  // namespace roadcalib
