// KITTI odometry sequences: ROOT/sequences/NN/{calib.txt, times.txt, image_0..3/NNNNNN.png,
// velodyne/NNNNNN.bin} and the poses ROOT/poses/NN.txt (or a file given in the options).
//
// calib.txt holds P0..P3 (rectified projections in rectified camera 0) and Tr (velodyne to
// rectified camera 0); poses/NN.txt holds one 3x4 T_world_cam0 a line, world being camera 0 at
// the first frame; times.txt the seconds of each frame. There is no IMU, so the vehicle frame is
// the velodyne's: T_vehicle_lidar = I, T_world_vehicle = T_world_cam0 * Tr, and the ground truth
// is T_cam_vehicle = T_cam_rect0 * Tr. The image size comes from the first image.
#pragma once

#include <filesystem>

#include "calib/io/drive.h"
#include "calib/io/drive_load_options.h"

namespace roadcalib {

// True when `folder` looks like an odometry sequence (it has calib.txt and times.txt).
bool IsKittiOdometrySequence(const std::filesystem::path& folder);

Drive LoadKittiOdometrySequence(const std::filesystem::path& sequence_folder,
                                const DriveLoadOptions& options);

}  // namespace roadcalib
