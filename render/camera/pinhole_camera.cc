#include "render/camera/pinhole_camera.h"

#include <cmath>
#include <sstream>

namespace roadcalib {

PinholeCamera PinholeCamera::FromK(const Eigen::Matrix3d& K, int width, int height) {
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = K(0, 0);
  camera.fy = K(1, 1);
  camera.cx = K(0, 2);
  camera.cy = K(1, 2);
  return camera;
}

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d K;
  K << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return K;
}

std::optional<Eigen::Vector2d> PinholeCamera::Project(const Eigen::Vector3d& p_cam,
                                                      double min_depth_m) const {
  if (!(p_cam.z() >= min_depth_m)) return std::nullopt;
  return Eigen::Vector2d(fx * p_cam.x() / p_cam.z() + cx, fy * p_cam.y() / p_cam.z() + cy);
}

Eigen::Vector3d PinholeCamera::Unproject(const Eigen::Vector2d& uv, double depth_m) const {
  return Eigen::Vector3d((uv.x() - cx) / fx * depth_m, (uv.y() - cy) / fy * depth_m, depth_m);
}

Eigen::Vector3d PinholeCamera::Ray(const Eigen::Vector2d& uv) const {
  return Unproject(uv, 1.0).normalized();
}

bool PinholeCamera::Contains(const Eigen::Vector2d& uv) const {
  return uv.x() >= -0.5 && uv.x() < width - 0.5 && uv.y() >= -0.5 && uv.y() < height - 0.5;
}

PinholeCamera PinholeCamera::Scaled(double scale) const {
  PinholeCamera scaled = *this;
  scaled.width = static_cast<int>(std::lround(width * scale));
  scaled.height = static_cast<int>(std::lround(height * scale));
  scaled.fx = fx * scale;
  scaled.fy = fy * scale;
  scaled.cx = (cx + 0.5) * scale - 0.5;
  scaled.cy = (cy + 0.5) * scale - 0.5;
  return scaled;
}

std::string PinholeCamera::Problem() const {
  std::ostringstream problem;
  if (width <= 0 || height <= 0) {
    problem << "image size " << width << "x" << height << " is not positive";
  } else if (!(fx > 0.0) || !(fy > 0.0) || !std::isfinite(fx) || !std::isfinite(fy)) {
    problem << "focal lengths fx=" << fx << ", fy=" << fy << " are not positive";
  } else if (!std::isfinite(cx) || !std::isfinite(cy)) {
    problem << "principal point is not finite";
  }
  return problem.str();
}

}  // namespace roadcalib
