#include "calib/map/plane_fit.h"

#include <Eigen/Eigenvalues>

namespace roadcalib {

std::optional<FittedPlane> FitPlane(const std::vector<Eigen::Vector3d>& points,
                                    const Eigen::Vector3d& toward) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  FittedPlane plane;
  plane.normal = solver.eigenvectors().col(0);
  if (plane.normal.dot(toward) < 0.0) plane.normal = -plane.normal;
  plane.d = -plane.normal.dot(mean);
  return plane;
}

}  // namespace roadcalib
