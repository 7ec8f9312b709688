// The cars in traffic (scene_description.h, MovingCar): where each is at a time, and the first of
// them a ray meets then. They are not in the Embree scene, which is static: every camera pixel
// and every LiDAR beam is traced at its own instant, so a car is intersected analytically as a
// box posed at that instant (a handful of boxes per ray).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "render/sim/road_centerline.h"
#include "render/sim/scene_description.h"

namespace roadcalib::sim {

struct TrafficHit {
  double distance_m = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, world frame, facing the ray
  Eigen::Vector2d face_uv = Eigen::Vector2d::Zero();  // on the face: along it and up
  std::size_t car = 0;                                // index into the scene's traffic
};

class Traffic {
 public:
  Traffic(const std::vector<MovingCar>& cars, const RoadCenterline& centerline);

  bool empty() const { return cars_.empty(); }
  // The car's frame at time t: origin on the road under its centre, x along its travel, z up.
  Eigen::Isometry3d T_world_car(std::size_t car, double time_s) const;
  // The nearest car the ray (unit direction) meets within [t_near, t_far] at time t.
  std::optional<TrafficHit> Trace(const Eigen::Vector3d& origin_world,
                                  const Eigen::Vector3d& direction_world, double t_near,
                                  double t_far, double time_s) const;

 private:
  std::vector<MovingCar> cars_;
  RoadCenterline centerline_;
};

}  // namespace roadcalib::sim
