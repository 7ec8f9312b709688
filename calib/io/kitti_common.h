// What KITTI's raw and odometry layouts share: four rectified cameras described by projection
// matrices P_i = K [I | t_i] in the frame of rectified camera 0, stereo pairs (0, 1) and (2, 3),
// zero-padded file numbers.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>

#include "render/camera/stereo_rig.h"

namespace roadcalib {

using KittiProjections = std::array<Eigen::Matrix<double, 3, 4>, 4>;

struct KittiCameraChoice {
  int camera = 0;   // the calibrated camera, 0..3
  int partner = 1;  // the other camera of its pair (0<->1, 2<->3)
  StereoRig stereo;
  Eigen::Isometry3d T_cam_rect0 = Eigen::Isometry3d::Identity();  // rectified cam 0 -> chosen cam
};

// Selects camera `camera` (0..3) among the projections read from `calib_file`; throws
// InputError naming the file when the camera number is invalid or P_i is not K [I | t].
KittiCameraChoice ChooseKittiCamera(const KittiProjections& P, int camera, int width, int height,
                                    const std::filesystem::path& calib_file);

// "0000000042" style names: `number` zero-padded to `digits`.
std::string KittiFrameName(int number, int digits);

}  // namespace roadcalib
