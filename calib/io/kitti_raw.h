// KITTI raw "*_sync" drives (the devkit's layout): DATE/calib_{cam_to_cam,velo_to_cam,
// imu_to_velo}.txt beside DATE/DATE_drive_NNNN_sync/{image_0X,velodyne_points,oxts}.
//
// The vehicle frame is the OXTS GPS/IMU unit's (x forward, y left, z up): it is the frame the
// poses are measured in, so the trajectory needs no extra calibration. World is the IMU pose at
// the first OXTS sample, as in the devkit's convertOxtsToPose. The ground truth follows from the
// calibration files:
//   T_cam_vehicle = T_cam_rect0 * R_rect_00 * [R|T]_velo_to_cam * [R|T]_imu_to_velo.
//
// Time: in a sync drive KITTI has already matched image i, scan i and OXTS sample i, each with its
// own sensor's stamp. Poses take the OXTS stamps, scans the scanner's (the instant it faced
// forward, each point's time from its azimuth), and images their scan's: the scanner triggers
// the cameras as it faces forward, and image_00's stamps come about 17 ms later
// (docs/frames.md).
#pragma once

#include <filesystem>

#include "calib/io/drive.h"
#include "calib/io/drive_load_options.h"

namespace roadcalib {

// True when `folder` looks like a KITTI raw drive (it has oxts/ and velodyne_points/).
bool IsKittiRawDrive(const std::filesystem::path& folder);

Drive LoadKittiRawDrive(const std::filesystem::path& drive_folder, const DriveLoadOptions& options);

// Seconds since the Unix epoch (UTC) of a KITTI timestamp "YYYY-MM-DD HH:MM:SS.fffffffff";
// returns false when the text is not one.
bool ParseKittiTimestamp(const std::string& text, double* seconds);

}  // namespace roadcalib
