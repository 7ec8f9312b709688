#include "calib/io/kitti_common.h"

#include <cstdio>

#include "calib/io/input_error.h"

namespace roadcalib {
namespace {

// Translation t of rectified camera i relative to rectified camera 0: p_i = p_0 + t.
Eigen::Vector3d RectifiedOffset(const Eigen::Matrix<double, 3, 4>& P) {
  return P.leftCols<3>().inverse() * P.col(3);
}

}  // namespace

KittiCameraChoice ChooseKittiCamera(const KittiProjections& P, int camera, int width, int height,
                                    const std::filesystem::path& calib_file) {
  if (camera < 0 || camera > 3) {
    throw InputError(calib_file, "camera " + std::to_string(camera) +
                                     " does not exist: KITTI cameras are numbered 0 to 3");
  }
  const Eigen::Matrix3d K = P[static_cast<std::size_t>(camera)].leftCols<3>();
  if (std::abs(K(1, 0)) > 1e-9 || std::abs(K(2, 0)) > 1e-9 || std::abs(K(2, 1)) > 1e-9 ||
      std::abs(K(2, 2) - 1.0) > 1e-9 || !(K(0, 0) > 0.0)) {
    throw InputError(calib_file, "projection matrix of camera " + std::to_string(camera) +
                                     " is not K [I | t] of a rectified camera");
  }
  KittiCameraChoice choice;
  choice.camera = camera;
  choice.partner = camera ^ 1;
  choice.stereo.camera = PinholeCamera::FromK(K, width, height);
  const Eigen::Vector3d t_camera = RectifiedOffset(P[static_cast<std::size_t>(camera)]);
  const Eigen::Vector3d t_partner = RectifiedOffset(P[static_cast<std::size_t>(choice.partner)]);
  choice.T_cam_rect0.translation() = t_camera;
  // The partner's centre in rectified-0 coordinates is -t_partner; in this camera, t_camera - t_partner.
  choice.stereo.partner_x_m = t_camera.x() - t_partner.x();
  return choice;
}

std::string KittiFrameName(int number, int digits) {
  char name[32];
  std::snprintf(name, sizeof(name), "%0*d", digits, number);
  return name;
}

}  // namespace roadcalib
