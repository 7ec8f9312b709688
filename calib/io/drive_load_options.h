// Options every drive loader honours.
#pragma once

#include <filesystem>
#include <optional>

#include "calib/io/drive.h"
#include "calib/io/lidar_scan.h"

namespace roadcalib {

struct DriveLoadOptions {
  // The calibrated camera. KITTI: 0 to 3 (0 grey left, 1 grey right, 2 colour left, 3 colour
  // right); native: 0 the manifest's camera, 1 its stereo partner. The other camera of the pair
  // becomes the partner, so a right camera can be calibrated as a camera of its own.
  int camera = 0;
  std::optional<FrameRange> frames;               // all frames when unset; scans are all kept
  std::optional<AzimuthRange> lidar_azimuth_deg;  // no crop when unset
  std::filesystem::path poses_file;  // KITTI odometry: poses/NN.txt when not beside sequences/
};

}  // namespace roadcalib
