// A pinhole model of a rectified (distortion-free) camera.
//
// Frame `cam`: x right, y down, z forward (optical axis), metres. Pixel coordinates (u, v) have
// their origin at the centre of the top-left pixel, as in OpenCV and the KITTI devkit, so pixel
// (i, j) covers u in [j - 0.5, j + 0.5) and v in [i - 0.5, i + 0.5).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace roadcalib {

struct PinholeCamera {
  int width = 0;    // pixels
  int height = 0;   // pixels
  double fx = 0.0;  // focal lengths, pixels
  double fy = 0.0;
  double cx = 0.0;  // principal point, pixels
  double cy = 0.0;

  static PinholeCamera FromK(const Eigen::Matrix3d& K, int width, int height);
  Eigen::Matrix3d K() const;

  // Projects a point given in the camera frame. Returns nothing for points closer to the image
  // plane than min_depth_m (behind the camera or on it); the result may lie outside the image.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_cam,
                                         double min_depth_m = 1e-6) const;
  // The point at `depth_m` along the optical axis that projects to pixel uv: the inverse of
  // Project for a known depth (z, not range).
  Eigen::Vector3d Unproject(const Eigen::Vector2d& uv, double depth_m) const;
  // Unit direction, in the camera frame, of the ray through pixel uv.
  Eigen::Vector3d Ray(const Eigen::Vector2d& uv) const;
  // Whether uv falls on a pixel of the image.
  bool Contains(const Eigen::Vector2d& uv) const;

  // The same camera at `scale` times the resolution (pyramid levels): pixel centres map as
  // u' = (u + 0.5) * scale - 0.5 so that the image area stays aligned.
  PinholeCamera Scaled(double scale) const;

  // Empty when the model is usable, else what is wrong with it.
  std::string Problem() const;
  bool Check() const { return Problem().empty(); }
};

}  // namespace roadcalib
