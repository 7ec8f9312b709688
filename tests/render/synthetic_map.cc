#include "tests/render/synthetic_map.h"

#include <cmath>

#include "render/geometry/rigid_transform.h"

namespace roadcalib::test {

float StripedRoad::StripeIntensity(double y_m) const {
  const double phase = y_m - stripe_period_m * std::floor(y_m / stripe_period_m);
  return phase < 0.5 * stripe_period_m ? 0.9F : 0.1F;
}

PointMap StripedRoad::Build() const {
  PointMap map;
  // Disc radius 0.8 spacing: a square grid is covered without holes (needs > spacing / sqrt 2).
  const float radius = static_cast<float>(0.8 * spacing_m);
  for (double x = x_min_m; x <= x_max_m + 1e-9; x += spacing_m) {
    for (double y = y_min_m; y <= y_max_m + 1e-9; y += spacing_m) {
      map.Add(Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), 0.0F),
              Eigen::Vector3f::UnitZ(), radius, StripeIntensity(y), 0);
    }
  }
  if (wall) {
    for (double y = -1.5; y <= 1.5 + 1e-9; y += spacing_m) {
      for (double z = spacing_m; z <= 2.0 + 1e-9; z += spacing_m) {
        map.Add(Eigen::Vector3f(static_cast<float>(wall_x_m), static_cast<float>(y),
                                static_cast<float>(z)),
                -Eigen::Vector3f::UnitX(), radius, wall_intensity, 1);
      }
    }
  }
  return map;
}

Eigen::Isometry3d RoadCameraPose_T_cam_world(double pitch_deg) {
  // Camera axes in the world: z (forward) = x_world pitched down, x (right) = -y_world.
  Eigen::Matrix3d R_world_cam;
  R_world_cam.col(0) = -Eigen::Vector3d::UnitY();
  R_world_cam.col(1) = -Eigen::Vector3d::UnitZ();
  R_world_cam.col(2) = Eigen::Vector3d::UnitX();
  const Eigen::Matrix3d pitch = RotationFromRpy(0.0, pitch_deg * M_PI / 180.0, 0.0);
  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();
  T_world_cam.linear() = pitch * R_world_cam;
  T_world_cam.translation() << 0.0, 0.0, 1.5;
  return T_world_cam.inverse();
}

PinholeCamera SmallCamera() {
  PinholeCamera camera;
  camera.width = 320;
  camera.height = 140;
  camera.fx = camera.fy = 200.0;
  camera.cx = 159.5;
  camera.cy = 69.5;
  return camera;
}

std::optional<AnalyticHit> TraceAnalytic(const StripedRoad& scene, const PinholeCamera& camera,
                                         const Eigen::Isometry3d& T_cam_world, double u, double v) {
  const Eigen::Isometry3d T_world_cam = T_cam_world.inverse();
  const Eigen::Vector3d origin = T_world_cam.translation();
  const Eigen::Vector3d d_cam((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
  const Eigen::Vector3d d = T_world_cam.rotation() * d_cam;  // unit z in camera: t is depth
  std::optional<AnalyticHit> best;
  if (d.z() < 0.0) {
    const double t = -origin.z() / d.z();
    const Eigen::Vector3d p = origin + t * d;
    if (p.x() >= scene.x_min_m && p.x() <= scene.x_max_m && p.y() >= scene.y_min_m &&
        p.y() <= scene.y_max_m) {
      best = AnalyticHit{p, t, scene.StripeIntensity(p.y()), false};
    }
  }
  if (scene.wall && d.x() > 0.0) {
    const double t = (scene.wall_x_m - origin.x()) / d.x();
    const Eigen::Vector3d p = origin + t * d;
    if (std::abs(p.y()) <= 1.5 && p.z() >= 0.0 && p.z() <= 2.0 && (!best || t < best->depth_m)) {
      best = AnalyticHit{p, t, scene.wall_intensity, true};
    }
  }
  return best;
}

}  // namespace roadcalib::test
