// The LiDAR's pose over one sweep, for de-skewing: each point moves with the pose at its own
// time, looked up on a 0.5 ms grid (5 mm at 10 m/s) rather than interpolated once per point.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <unordered_map>

#include "calib/io/trajectory.h"

namespace roadcalib {

class SweepPoses {
 public:
  static constexpr double kStepS = 5e-4;

  // trajectory must outlive this.
  SweepPoses(const Trajectory& trajectory, const Eigen::Isometry3d& T_vehicle_lidar,
             double sweep_time_s)
      : trajectory_(&trajectory), T_vehicle_lidar_(T_vehicle_lidar), sweep_time_s_(sweep_time_s) {}

  // T_world_lidar at sweep_time_s + offset_s (rounded to the grid); null where the trajectory
  // does not reach (such points are left out, not given invented poses).
  const Eigen::Isometry3d* At(double offset_s) {
    const long step = std::lround(offset_s / kStepS);
    auto found = cache_.find(step);
    if (found == cache_.end()) {
      const double t_s = sweep_time_s_ + static_cast<double>(step) * kStepS;
      if (!trajectory_->Covers(t_s)) return nullptr;
      found = cache_.emplace(step, trajectory_->T_world_vehicle(t_s) * T_vehicle_lidar_).first;
    }
    return &found->second;
  }

 private:
  const Trajectory* trajectory_;
  Eigen::Isometry3d T_vehicle_lidar_;
  double sweep_time_s_;
  std::unordered_map<long, Eigen::Isometry3d> cache_;
};

}  // namespace roadcalib
