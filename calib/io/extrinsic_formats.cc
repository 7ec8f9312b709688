#include "calib/io/extrinsic_formats.h"

#include <fmt/core.h>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

std::string MatrixRows(const Eigen::Isometry3d& T) {
  std::string text;
  for (int r = 0; r < 4; ++r) {
    text += fmt::format("  [{:+.9f} {:+.9f} {:+.9f} {:+.9f}]\n", T(r, 0), T(r, 1), T(r, 2), T(r, 3));
  }
  return text;
}

std::string PoseLines(const std::string& name, const Eigen::Isometry3d& T) {
  const Vector6d v = ToXyzRpy(T);
  const Eigen::Quaterniond q(T.rotation());
  return fmt::format(
      "{}\n{}  xyz (m)            {:+.6f} {:+.6f} {:+.6f}\n"
      "  rpy (rad)          {:+.9f} {:+.9f} {:+.9f}   (R = Rz(yaw) Ry(pitch) Rx(roll))\n"
      "  quaternion x y z w {:+.9f} {:+.9f} {:+.9f} {:+.9f}\n",
      name, MatrixRows(T), v[0], v[1], v[2], v[3], v[4], v[5], q.x(), q.y(), q.z(), q.w());
}

ExtrinsicFormat Matrices(const Eigen::Isometry3d& T_vehicle_cam, const ExtrinsicFrames& frames) {
  const std::string convention = fmt::format(
      "# {} (vehicle): x forward, y left, z up. {} (camera, its optical frame): x right, y down,\n"
      "# z forward. T_a_b maps a point from frame b into frame a: p_a = T_a_b p_b.\n",
      frames.vehicle, frames.camera);
  return {"extrinsic.txt", "Matrices, xyz, rpy and quaternion",
          convention + PoseLines("T_" + frames.vehicle + "_" + frames.camera +
                                     " (the camera's pose on the vehicle):",
                                 T_vehicle_cam) +
              PoseLines("T_" + frames.camera + "_" + frames.vehicle + ":", T_vehicle_cam.inverse())};
}

ExtrinsicFormat Ros(const Eigen::Isometry3d& T_vehicle_cam, const ExtrinsicFrames& frames) {
  const Eigen::Vector3d t = T_vehicle_cam.translation();
  const Eigen::Quaterniond q(T_vehicle_cam.rotation());
  return {"extrinsic_ros.txt", "ROS static transform (ROS 1, then ROS 2)",
          fmt::format("rosrun tf2_ros static_transform_publisher {:.6f} {:.6f} {:.6f} {:.9f} {:.9f} "
                      "{:.9f} {:.9f} {} {}\n"
                      "ros2 run tf2_ros static_transform_publisher --x {:.6f} --y {:.6f} --z {:.6f} "
                      "--qx {:.9f} --qy {:.9f} --qz {:.9f} --qw {:.9f} --frame-id {} "
                      "--child-frame-id {}\n",
                      t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), frames.vehicle, frames.camera,
                      t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), frames.vehicle,
                      frames.camera)};
}

ExtrinsicFormat Urdf(const Eigen::Isometry3d& T_vehicle_cam, const ExtrinsicFrames& frames) {
  const Vector6d v = ToXyzRpy(T_vehicle_cam);  // URDF's rpy: fixed axes X, Y, Z, as ours
  return {"extrinsic_urdf.xml", "URDF joint",
          fmt::format("<joint name=\"{0}_to_{1}\" type=\"fixed\">\n  <parent link=\"{0}\"/>\n"
                      "  <child link=\"{1}\"/>\n  <origin xyz=\"{2:.6f} {3:.6f} {4:.6f}\" "
                      "rpy=\"{5:.9f} {6:.9f} {7:.9f}\"/>\n</joint>\n",
                      frames.vehicle, frames.camera, v[0], v[1], v[2], v[3], v[4], v[5])};
}

ExtrinsicFormat Kitti(const Eigen::Isometry3d& T_vehicle_cam,
                      const std::vector<std::pair<std::string, Eigen::Isometry3d>>& lidars) {
  // calib.txt's Tr of KITTI odometry: p_cam = Tr p_lidar, its 3x4 rows; the first LiDAR's as Tr,
  // every LiDAR's under its own name too.
  std::string text;
  const auto line = [](const std::string& key, const Eigen::Isometry3d& T) {
    std::string numbers;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) numbers += fmt::format(" {:.12e}", T(r, c));
    }
    return key + ":" + numbers + "\n";
  };
  for (std::size_t i = 0; i < lidars.size(); ++i) {
    const Eigen::Isometry3d T_cam_lidar = T_vehicle_cam.inverse() * lidars[i].second;
    if (i == 0) text += line("Tr", T_cam_lidar);
    text += line("Tr_" + lidars[i].first, T_cam_lidar);
  }
  return {"extrinsic_kitti.txt", "KITTI calib.txt Tr (p_cam = Tr p_lidar)", text};
}

ExtrinsicFormat Autoware(const Eigen::Isometry3d& T_vehicle_cam, const ExtrinsicFrames& frames) {
  const Vector6d v = ToXyzRpy(T_vehicle_cam);
  return {"extrinsic_autoware.yaml", "Autoware sensor_kit_calibration.yaml entry",
          fmt::format("{}:\n  {}:\n    x: {:.6f}\n    y: {:.6f}\n    z: {:.6f}\n    roll: {:.9f}\n"
                      "    pitch: {:.9f}\n    yaw: {:.9f}\n",
                      frames.vehicle, frames.camera, v[0], v[1], v[2], v[3], v[4], v[5])};
}

}  // namespace

std::vector<ExtrinsicFormat> ExtrinsicFormats(
    const Eigen::Isometry3d& T_vehicle_cam,
    const std::vector<std::pair<std::string, Eigen::Isometry3d>>& T_vehicle_lidar,
    const ExtrinsicFrames& frames) {
  std::vector<ExtrinsicFormat> formats = {Matrices(T_vehicle_cam, frames), Ros(T_vehicle_cam, frames),
                                          Urdf(T_vehicle_cam, frames)};
  if (!T_vehicle_lidar.empty()) formats.push_back(Kitti(T_vehicle_cam, T_vehicle_lidar));
  formats.push_back(Autoware(T_vehicle_cam, frames));
  return formats;
}

}  // namespace roadcalib
