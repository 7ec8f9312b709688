#include "render/sim/traffic.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/sim/ray_box.h"

namespace roadcalib::sim {

Traffic::Traffic(const std::vector<MovingCar>& cars, const RoadCenterline& centerline)
    : cars_(cars), centerline_(centerline) {}

namespace {

// The car's lateral offset at time t and its rate of change (m/s): a smooth lane change.
std::pair<double, double> Offset(const MovingCar& c, double t) {
  if (c.change_at_s < 0.0 || t <= c.change_at_s) return {c.offset_m, 0.0};
  const double x = std::min(1.0, (t - c.change_at_s) / c.change_s);
  const double smooth = x * x * (3.0 - 2.0 * x);
  const double rate = x < 1.0 ? 6.0 * x * (1.0 - x) / c.change_s : 0.0;
  const double span = c.change_to_m - c.offset_m;
  return {c.offset_m + span * smooth, span * rate};
}

}  // namespace

Eigen::Isometry3d Traffic::T_world_car(std::size_t car, double time_s) const {
  const MovingCar& c = cars_[car];
  const double s = c.at_m + c.speed_mps * time_s;
  const auto [offset, offset_rate] = Offset(c, time_s);
  const Eigen::Vector2d xy = centerline_.ToWorld(s, offset);
  // Heading: along the road, turned towards the lane it moves to.
  const double heading = centerline_.Heading(s) + std::atan2(offset_rate, c.speed_mps);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  return T;
}

std::optional<TrafficHit> Traffic::Trace(const Eigen::Vector3d& origin_world,
                                         const Eigen::Vector3d& direction_world, double t_near,
                                         double t_far, double time_s) const {
  std::optional<TrafficHit> best;
  for (std::size_t i = 0; i < cars_.size(); ++i) {
    const MovingCar& c = cars_[i];
    const Eigen::Isometry3d T_world_car = this->T_world_car(i, time_s);
    const Eigen::Vector3d origin = T_world_car.inverse() * origin_world;
    const Eigen::Vector3d direction = T_world_car.linear().transpose() * direction_world;
    const Eigen::Vector3d half(0.5 * c.length_m, 0.5 * c.width_m, 0.0);
    const Eigen::Vector3d lo(-half.x(), -half.y(), c.clearance_m);
    const Eigen::Vector3d hi(half.x(), half.y(), c.height_m);
    const double far = best ? best->distance_m : t_far;
    const auto entry = RayBoxEntry(origin, direction, lo, hi, t_near, far);
    if (!entry) continue;
    Eigen::Vector3d normal_car = Eigen::Vector3d::Zero();
    normal_car[entry->axis] = entry->side;
    const Eigen::Vector3d p = origin + entry->distance * direction;
    TrafficHit hit;
    hit.distance_m = entry->distance;
    hit.normal = T_world_car.linear() * normal_car;
    hit.face_uv = entry->axis == 0 ? Eigen::Vector2d(p.y(), p.z()) : Eigen::Vector2d(p.x(), p.z());
    hit.car = i;
    best = hit;
  }
  return best;
}

}  // namespace roadcalib::sim
