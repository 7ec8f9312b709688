// Rigid transforms and the paper's 6-vector parameterisation.
//
// Convention (ARCHITECTURE.md "Frames and names"): a transform named T_a_b maps coordinates in
// frame b to frame a, p_a = T_a_b * p_b. The paper writes the same transform T_a^b and its tuple
// t_a^b = {tx, ty, tz, rx, ry, rz} (section III-A): metres and radians, with the rotation
// R = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include <Eigen/Geometry>

namespace roadcalib {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// The 6-vector's parameters by name, in order, as the reports and tables print them.
inline constexpr const char* kXyzRpyNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};

// {tx, ty, tz, roll, pitch, yaw} of T (metres, radians). Pitch lies in [-pi/2, pi/2]; at exactly
// +-pi/2 roll and yaw are not separable and roll is returned as 0.
Vector6d ToXyzRpy(const Eigen::Isometry3d& T);

// The transform whose 6-vector is xyz_rpy; the inverse of ToXyzRpy.
Eigen::Isometry3d FromXyzRpy(const Vector6d& xyz_rpy);

// R = Rz(yaw) * Ry(pitch) * Rx(roll), angles in radians.
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

// SE(3) interpolation between two poses: slerp of the rotations and lerp of the translations,
// s = 0 gives T_a, s = 1 gives T_b. Both poses must map into the same frame.
Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& T_a, const Eigen::Isometry3d& T_b, double s);

// Angle of the rotation part of T in radians, in [0, pi].
double RotationAngle(const Eigen::Isometry3d& T);

// Builds a transform from a 4x4 (or 3x4 top rows) matrix read from a file whose rotation is only
// approximately orthonormal (calibration files print 7 digits): the rotation is projected onto
// SO(3) by SVD. Returns false when the rotation is not close to a rotation at all (max entry
// error above `tolerance`) or the last row is not (0, 0, 0, 1), so callers can name the file.
bool TryMakeIsometry(const Eigen::Matrix4d& matrix, Eigen::Isometry3d* T, double tolerance = 1e-3);

}  // namespace roadcalib
