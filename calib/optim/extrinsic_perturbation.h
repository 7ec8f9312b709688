// The optimiser's unknowns: a small 6-D perturbation of the initial T_cam_vehicle, not raw Euler
// angles of it (a forward camera's T_cam_vehicle sits near pitch -90 degrees, a gimbal lock).
// delta = {dx, dy, dz, droll, dpitch, dyaw} moves the camera on the vehicle: translation along
// the vehicle's axes (x forward, y left, z up) and rotation about them through the camera centre,
// so the axes of cost curves and uncertainties read as "forward, lateral, height, roll, ...".
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {

// T_cam_vehicle moved by delta.
Eigen::Isometry3d PerturbExtrinsic(const Eigen::Isometry3d& T_cam_vehicle, const Vector6d& delta);

// The delta that PerturbExtrinsic needs to go from `from` to `to`.
Vector6d ExtrinsicDelta(const Eigen::Isometry3d& from_T_cam_vehicle,
                        const Eigen::Isometry3d& to_T_cam_vehicle);

// A seeded offset, uniform within +-max_translation_m and +-max_rotation_rad per axis.
Vector6d RandomOffset(double max_translation_m, double max_rotation_rad, std::uint64_t seed);

}  // namespace roadcalib
