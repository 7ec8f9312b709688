#include "calib/optim/extrinsic_perturbation.h"

#include <random>

namespace roadcalib {

Eigen::Isometry3d PerturbExtrinsic(const Eigen::Isometry3d& T_cam_vehicle, const Vector6d& delta) {
  Eigen::Isometry3d T_vehicle_cam = T_cam_vehicle.inverse();
  T_vehicle_cam.linear() = RotationFromRpy(delta[3], delta[4], delta[5]) * T_vehicle_cam.linear();
  T_vehicle_cam.translation() += delta.head<3>();
  return T_vehicle_cam.inverse();
}

Vector6d ExtrinsicDelta(const Eigen::Isometry3d& from_T_cam_vehicle,
                        const Eigen::Isometry3d& to_T_cam_vehicle) {
  const Eigen::Isometry3d from = from_T_cam_vehicle.inverse();
  const Eigen::Isometry3d to = to_T_cam_vehicle.inverse();
  Eigen::Isometry3d rotation = Eigen::Isometry3d::Identity();
  rotation.linear() = to.linear() * from.linear().transpose();
  Vector6d delta = ToXyzRpy(rotation);
  delta.head<3>() = to.translation() - from.translation();
  return delta;
}

Vector6d RandomOffset(double max_translation_m, double max_rotation_rad, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Vector6d delta;
  for (int i = 0; i < 6; ++i) delta[i] = unit(rng) * (i < 3 ? max_translation_m : max_rotation_rad);
  return delta;
}

}  // namespace roadcalib
