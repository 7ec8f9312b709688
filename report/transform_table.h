// HTML tables of a rigid transform for the report: the 4x4 matrix, xyz (m) and roll-pitch-yaw
// (deg, R = Rz(yaw) Ry(pitch) Rx(roll)) and the quaternion (x, y, z, w).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {

// "x +0.1234 y ... m, roll ... deg" of a 6-vector (metres, radians).
std::string AxesText(const Vector6d& v, int translation_decimals = 4, int rotation_decimals = 3);

// A <div> holding the matrix table and the xyz-rpy and quaternion lines, titled `name`.
std::string TransformHtml(const std::string& name, const Eigen::Isometry3d& T);

}  // namespace roadcalib
