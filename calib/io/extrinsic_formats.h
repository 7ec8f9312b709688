// The calibrated extrinsic in the forms the stacks that use it read, ready to paste: matrices
// both ways with xyz, rpy and a quaternion; ROS 1 and ROS 2 static_transform_publisher lines; a
// URDF fixed joint; KITTI's Tr: lines; an Autoware sensor_kit_calibration.yaml entry. `calibrate`
// writes each beside calibration.json and the report shows them.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

namespace roadcalib {

// The frames' names in those outputs. The camera frame is its optical frame (x right, y down, z
// forward: ROS's *_optical_frame); the vehicle frame is x forward, y left, z up (ROS's base_link).
struct ExtrinsicFrames {
  std::string vehicle = "base_link";
  std::string camera = "camera_optical_frame";
};

struct ExtrinsicFormat {
  std::string file;   // its name beside calibration.json
  std::string title;  // what it is, for the report
  std::string text;
};

// Every form of T_vehicle_cam (the camera's pose on the vehicle), and of T_cam_lidar for each
// LiDAR (name, T_vehicle_lidar) where a form is per LiDAR (KITTI's Tr).
std::vector<ExtrinsicFormat> ExtrinsicFormats(
    const Eigen::Isometry3d& T_vehicle_cam,
    const std::vector<std::pair<std::string, Eigen::Isometry3d>>& T_vehicle_lidar,
    const ExtrinsicFrames& frames);

}  // namespace roadcalib
