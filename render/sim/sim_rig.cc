#include "render/sim/sim_rig.h"

#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib::sim {
namespace {

Eigen::Isometry3d Pose(double x, double y, double z, double roll_deg, double pitch_deg,
                       double yaw_deg) {
  Vector6d v;
  v << x, y, z, roll_deg * kDegToRad, pitch_deg * kDegToRad, yaw_deg * kDegToRad;
  return FromXyzRpy(v);
}

}  // namespace

Eigen::Isometry3d SimRig::T_cam_vehicle() const {
  // The camera body looks along vehicle +x; the optical frame's axes in the body frame are
  // x_cam = -y, y_cam = -z, z_cam = +x.
  Eigen::Matrix3d R_body_cam;
  R_body_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T_vehicle_cam = Eigen::Isometry3d::Identity();
  T_vehicle_cam.linear() =
      RotationFromRpy(camera_roll_deg * kDegToRad, camera_pitch_deg * kDegToRad,
                      camera_yaw_deg * kDegToRad) *
      R_body_cam;
  T_vehicle_cam.translation() = camera_position_vehicle;
  return T_vehicle_cam.inverse();
}

std::string SimRig::Problem() const {
  if (const std::string p = camera.Problem(); !p.empty()) return "camera: " + p;
  if (!(baseline_m > 0.0)) return "stereo baseline must be > 0";
  if (lidars.empty()) return "the rig needs at least one LiDAR";
  for (const LidarSpec& lidar : lidars) {
    if (const std::string p = lidar.Problem(); !p.empty()) return p;
  }
  return {};
}

std::vector<LidarSpec> SimRig::DefaultLidars() {
  LidarSpec left;
  left.name = "lidar_left";
  // Rolled outwards (negative roll tilts its up axis to the left): the left half of its scan
  // dips towards the road beside the vehicle.
  left.T_vehicle_lidar = Pose(0.0, 0.75, 1.95, -30.0, 0.0, 0.0);
  LidarSpec right = left;
  right.name = "lidar_right";
  right.T_vehicle_lidar = Pose(0.0, -0.75, 1.95, 30.0, 0.0, 0.0);
  return {left, right};
}

LidarSpec SimRig::Rear2dLidar() {
  LidarSpec rear;
  rear.name = "lidar_rear2d";
  rear.elevations_deg = {0.0};
  rear.azimuth_step_deg = 0.25;
  rear.rate_hz = 25.0;
  rear.max_range_m = 60.0;
  rear.range_noise_m = 0.01;
  // On the rear bumper facing backwards, pitched 4 degrees down.
  rear.T_vehicle_lidar = Pose(-1.05, 0.0, 0.5, 0.0, 4.0, 180.0);
  rear.blocked_half_angle_deg = 90.0;  // the bumper hides the whole forward half
  return rear;
}

}  // namespace roadcalib::sim
