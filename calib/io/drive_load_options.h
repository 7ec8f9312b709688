// Options every drive loader honours.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "calib/io/drive.h"
#include "calib/io/lidar_scan.h"

namespace roadcalib {

// The common elevation error the LiDAR-odometry literature finds in KITTI's HDL-64E scans
// (lidar_scan.h, CorrectElevation). Not applied by default: KITTI's own calibrations were made
// with the scans as published, and roadcalib's results are measured against them
// (docs/real-roads.md).
inline constexpr double kKittiHdl64ElevationErrorDeg = 0.205;

// Where a KITTI raw drive's trajectory takes its positions from. The OXTS blends GPS into its
// published latitude, longitude and altitude; without an RTK fix they wander against its own
// attitude by tenths of a degree over the seconds between an image and the sweeps that map the
// road it shows (docs/real-roads.md). Its velocity (forward and left along the earth's surface,
// up perpendicular to it), integrated with its heading, is consistent with that attitude over
// such spans and drifts only over the drive, but its height can drift by decimetres over a drive
// of a minute, where the GPS altitude, levelled on the road (calib/map/road_levelling.h), holds.
enum class OxtsPositions {
  kGps,                 // latitude, longitude and altitude, as the devkit reads them
  kVelocity,            // the velocity integrated with the heading, all three axes
  kVelocityHorizontal,  // east and north from the velocity, the height from the altitude
};

// "gps" | "velocity" | "velocity-horizontal"; throws std::invalid_argument naming the accepted
// words.
OxtsPositions ParseOxtsPositions(const std::string& text);
const char* OxtsPositionsName(OxtsPositions positions);

struct DriveLoadOptions {
  // The calibrated camera. KITTI: 0 to 3 (0 grey left, 1 grey right, 2 colour left, 3 colour
  // right); native: 0 the manifest's camera, 1 its stereo partner. The other camera of the pair
  // becomes the partner, so a right camera can be calibrated as a camera of its own.
  int camera = 0;
  std::optional<FrameRange> frames;               // all frames when unset; scans are all kept
  std::optional<AzimuthRange> lidar_azimuth_deg;  // no crop when unset
  // KITTI (raw and odometry): added to the elevation of every scan point (CorrectElevation).
  double kitti_elevation_correction_deg = 0.0;
  OxtsPositions oxts_positions = OxtsPositions::kVelocityHorizontal;  // KITTI raw
  std::filesystem::path poses_file;  // KITTI odometry: poses/NN.txt when not beside sequences/
};

}  // namespace roadcalib
