// Maps of simple geometry with a known analytic image, for renderer tests and benchmarks:
// a road plane z = 0 (world: x forward, y left, z up) painted with longitudinal stripes, and
// optionally a wall standing on it.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "render/camera/pinhole_camera.h"
#include "render/map/point_map.h"

namespace roadcalib::test {

struct StripedRoad {
  double x_min_m = 2.0, x_max_m = 30.0;   // extent of the plane
  double y_min_m = -8.0, y_max_m = 8.0;
  double spacing_m = 0.05;                // grid spacing of the points
  double stripe_period_m = 1.0;           // intensity 0.9 where y mod period < period / 2, else 0.1
  bool wall = false;                      // a wall at x = wall_x_m, |y| < 1.5 m, 0 < z < 2 m
  double wall_x_m = 10.0;
  float wall_intensity = 0.5F;

  PointMap Build() const;
  float StripeIntensity(double y_m) const;
};

// A forward camera 1.5 m above the road at x = 0, pitched down by `pitch_deg`.
Eigen::Isometry3d RoadCameraPose_T_cam_world(double pitch_deg);
PinholeCamera SmallCamera();  // 320x140, f = 200

// Where the ray through pixel (u, v) first meets the road or the wall: the world point, its
// depth in the camera and the intensity the scene has there. Nothing when it meets neither.
struct AnalyticHit {
  Eigen::Vector3d point_world;
  double depth_m;
  float intensity;
  bool on_wall;
};
std::optional<AnalyticHit> TraceAnalytic(const StripedRoad& scene, const PinholeCamera& camera,
                                         const Eigen::Isometry3d& T_cam_world, double u, double v);

}  // namespace roadcalib::test
