// Options every drive loader honours.
#pragma once

#include <filesystem>
#include <optional>

#include "calib/io/drive.h"
#include "calib/io/lidar_scan.h"

namespace roadcalib {

// The common elevation error the LiDAR-odometry literature finds in KITTI's HDL-64E scans
// (lidar_scan.h, CorrectElevation). Not applied by default: KITTI's own calibrations were made
// with the scans as published, and roadcalib's results are measured against them
// (docs/real-roads.md).
inline constexpr double kKittiHdl64ElevationErrorDeg = 0.205;

struct DriveLoadOptions {
  // The calibrated camera. KITTI: 0 to 3 (0 grey left, 1 grey right, 2 colour left, 3 colour
  // right); native: 0 the manifest's camera, 1 its stereo partner. The other camera of the pair
  // becomes the partner, so a right camera can be calibrated as a camera of its own.
  int camera = 0;
  std::optional<FrameRange> frames;               // all frames when unset; scans are all kept
  std::optional<AzimuthRange> lidar_azimuth_deg;  // no crop when unset
  // KITTI (raw and odometry): added to the elevation of every scan point (CorrectElevation).
  double kitti_elevation_correction_deg = 0.0;
  std::filesystem::path poses_file;  // KITTI odometry: poses/NN.txt when not beside sequences/
};

}  // namespace roadcalib
