// The simulated sensor rig, in the vehicle frame (x forward, y left, z up; origin on the road
// under the rear axle).
//
// Defaults: a forward rectified stereo pair (1280x560, f = 800 px, baseline 0.5 m) at the
// windscreen, 1.6 m high, pitched 3 degrees down; two VLP-16 LiDARs on the roof corners behind
// it, rolled 30 degrees outwards so that their beams sweep the road beside and behind the
// vehicle, each with its mount occluding the forward 120 degrees (LidarSpec). An optional 2D
// LiDAR on the rear bumper faces backwards, pitched down to meet the road about 7 m behind.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "render/camera/pinhole_camera.h"
#include "render/sim/lidar_model.h"

namespace roadcalib::sim {

struct SimRig {
  PinholeCamera camera = {1280, 560, 800.0, 800.0, 639.5, 279.5};  // at image scale 1
  double baseline_m = 0.5;  // the partner (right) camera sits this far along cam +x
  Eigen::Vector3d camera_position_vehicle{1.8, 0.25, 1.6};  // the left (calibrated) camera
  double camera_roll_deg = 0.0;   // of the camera body in the vehicle frame
  double camera_pitch_deg = 3.0;  // positive looks down
  double camera_yaw_deg = 0.0;
  std::vector<LidarSpec> lidars = DefaultLidars();
  VehicleBody body;

  // The true extrinsic: T_cam_vehicle (frame cam: x right, y down, z forward).
  Eigen::Isometry3d T_cam_vehicle() const;
  std::string Problem() const;

  static std::vector<LidarSpec> DefaultLidars();
  static LidarSpec Rear2dLidar();
};

}  // namespace roadcalib::sim
