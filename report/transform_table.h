// HTML tables of a rigid transform for the report: the 4x4 matrix, xyz (m) and roll-pitch-yaw
// (deg, R = Rz(yaw) Ry(pitch) Rx(roll)) and the quaternion (x, y, z, w).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {

// "x +0.1234 y ... m, roll ... deg" of a 6-vector (metres, radians).
std::string AxesText(const Vector6d& v, int translation_decimals = 4, int rotation_decimals = 3);

// Where a camera sits on the vehicle and where it looks, in words, from T_vehicle_cam (vehicle
// frame x forward, y left, z up; camera frame x right, y down, z along the optical axis): its
// position, how far its optical axis turns left or right of straight ahead and tilts up or
// down from level, and how far the image is rolled about that axis (clockwise as seen from
// behind the camera, positive). Plain HTML text.
std::string CameraPoseInWords(const Eigen::Isometry3d& T_vehicle_cam);

// A <div> holding the matrix table and the xyz-rpy and quaternion lines, titled `name`.
std::string TransformHtml(const std::string& name, const Eigen::Isometry3d& T);

}  // namespace roadcalib
