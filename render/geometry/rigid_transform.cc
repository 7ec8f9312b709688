#include "render/geometry/rigid_transform.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace roadcalib {

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Vector6d ToXyzRpy(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.rotation();
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin(p), R(2,1) = cos(p) sin(r), R(2,2) = cos(p) cos(r),
  // R(1,0) = sin(y) cos(p), R(0,0) = cos(y) cos(p).
  const double sin_pitch = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sin_pitch);
  double roll = 0.0;
  double yaw = 0.0;
  if (std::abs(sin_pitch) < 1.0 - 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only yaw - sign(pitch) * roll is defined; put it all in yaw.
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  Vector6d v;
  v << T.translation(), roll, pitch, yaw;
  return v;
}

Eigen::Isometry3d FromXyzRpy(const Vector6d& xyz_rpy) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationFromRpy(xyz_rpy[3], xyz_rpy[4], xyz_rpy[5]);
  T.translation() = xyz_rpy.head<3>();
  return T;
}

Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& T_a, const Eigen::Isometry3d& T_b,
                              double s) {
  const Eigen::Quaterniond q_a(T_a.rotation());
  const Eigen::Quaterniond q_b(T_b.rotation());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q_a.slerp(s, q_b).toRotationMatrix();
  T.translation() = (1.0 - s) * T_a.translation() + s * T_b.translation();
  return T;
}

double RotationAngle(const Eigen::Isometry3d& T) {
  return Eigen::AngleAxisd(T.rotation()).angle();
}

bool TryMakeIsometry(const Eigen::Matrix4d& matrix, Eigen::Isometry3d* T, double tolerance) {
  if (!matrix.allFinite()) return false;
  if ((matrix.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > tolerance) {
    return false;
  }
  const Eigen::Matrix3d M = matrix.topLeftCorner<3, 3>();
  Eigen::Matrix3d R = M;
  // Re-project only what is not already orthonormal, so that writing and reading a transform
  // again gives the same bits.
  if ((M.transpose() * M - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-14) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    R = svd.matrixU() * svd.matrixV().transpose();
  }
  if (R.determinant() < 0.0) return false;
  if ((R - M).cwiseAbs().maxCoeff() > tolerance) return false;
  *T = Eigen::Isometry3d::Identity();
  T->linear() = R;
  T->translation() = matrix.topRightCorner<3, 1>();
  return true;
}

}  // namespace roadcalib
