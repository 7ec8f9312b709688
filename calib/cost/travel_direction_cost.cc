#include "calib/cost/travel_direction_cost.h"

#include <algorithm>
#include <cmath>

namespace roadcalib {

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

double RightDeg(const Eigen::Vector3d& d) { return std::atan2(d.x(), d.z()) * kDegPerRad; }
double DownDeg(const Eigen::Vector3d& d) {
  return std::atan2(d.y(), std::hypot(d.x(), d.z())) * kDegPerRad;
}

}  // namespace

std::vector<TravelPair> MakeTravelPairs(const std::vector<StereoMotion>& motions,
                                        const Trajectory& trajectory,
                                        const TravelDirectionOptions& options) {
  std::vector<TravelPair> pairs;
  for (const StereoMotion& motion : motions) {
    const Eigen::Isometry3d T_vehicle1_vehicle2 =
        trajectory.T_world_vehicle(motion.first_time_s).inverse() *
        trajectory.T_world_vehicle(motion.second_time_s);
    const Eigen::Vector3d camera_travel = motion.T_cam1_cam2.translation();
    if (camera_travel.norm() < options.min_travel_m ||
        T_vehicle1_vehicle2.translation().norm() < options.min_travel_m) {
      continue;
    }
    pairs.push_back({motion.first_frame, motion.second_frame, camera_travel.normalized(),
                     T_vehicle1_vehicle2});
  }
  return pairs;
}

TravelResidual TravelDirectionResidual(const TravelPair& pair,
                                       const Eigen::Isometry3d& T_cam_vehicle) {
  const Eigen::Vector3d odometry =
      (T_cam_vehicle * pair.T_vehicle1_vehicle2 * T_cam_vehicle.inverse()).translation();
  TravelResidual residual;
  residual.right_deg = RightDeg(odometry) - RightDeg(pair.camera_direction);
  residual.down_deg = DownDeg(odometry) - DownDeg(pair.camera_direction);
  residual.angle_deg =
      std::atan2(odometry.cross(pair.camera_direction).norm(), odometry.dot(pair.camera_direction)) *
      kDegPerRad;
  return residual;
}

double TravelDirectionCost(const std::vector<TravelPair>& pairs,
                           const Eigen::Isometry3d& T_cam_vehicle,
                           const TravelDirectionOptions& options) {
  if (pairs.empty()) return 0.0;
  double sum = 0.0;
  for (const TravelPair& pair : pairs) {
    const double angle =
        std::min(TravelDirectionResidual(pair, T_cam_vehicle).angle_deg, options.truncation_deg);
    sum += angle * angle;
  }
  return sum / static_cast<double>(pairs.size());
}

}  // namespace roadcalib
