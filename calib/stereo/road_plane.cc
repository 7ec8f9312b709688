#include "calib/stereo/road_plane.h"

#include <opencv2/core.hpp>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "calib/map/plane_fit.h"

namespace roadcalib {

bool RoadPlaneOptions::Check() const {
  return max_points >= 3 && max_depth_m > 0.0 && ransac_iterations >= 1 &&
         inlier_distance_m > 0.0 && min_points >= 3;
}


RoadPlane FitRoadPlane(const cv::Mat& disparity, const cv::Mat& road_mask, const StereoRig& rig,
                       const RoadPlaneOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FitRoadPlane: invalid RoadPlaneOptions");
  if (disparity.type() != CV_32F || road_mask.type() != CV_8UC1 ||
      disparity.size() != road_mask.size()) {
    throw std::invalid_argument("FitRoadPlane: needs a CV_32F disparity and a CV_8U mask of its size");
  }
  RoadPlane plane;
  const PinholeCamera& camera = rig.camera;
  const double fb = camera.fx * rig.BaselineM();
  const double min_disparity = fb / options.max_depth_m;
  const int road_pixels = cv::countNonZero(road_mask);
  const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(
                                   static_cast<double>(road_pixels) / options.max_points))));
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < disparity.rows; v += step) {
    const float* d = disparity.ptr<float>(v);
    const std::uint8_t* m = road_mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < disparity.cols; u += step) {
      if (!m[u] || d[u] < min_disparity) continue;
      const double z = fb / d[u];
      points.emplace_back((u - camera.cx) * z / camera.fx, (v - camera.cy) * z / camera.fy, z);
    }
  }
  plane.points = static_cast<int>(points.size());
  if (plane.points < options.min_points) {
    plane.message = "too few road points for a plane (" + std::to_string(plane.points) + ")";
    return plane;
  }
  std::mt19937_64 random(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  int best_inliers = 0;
  Eigen::Vector3d best_normal = Eigen::Vector3d::Zero();
  double best_distance = 0.0;
  for (int i = 0; i < options.ransac_iterations; ++i) {
    const Eigen::Vector3d& a = points[pick(random)];
    const Eigen::Vector3d& b = points[pick(random)];
    const Eigen::Vector3d& c = points[pick(random)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    const double d = -n.dot(a);
    int inliers = 0;
    for (const auto& p : points) inliers += std::abs(n.dot(p) + d) <= options.inlier_distance_m;
    if (inliers > best_inliers) {
      best_inliers = inliers;
      best_normal = n;
      best_distance = d;
    }
  }
  if (best_inliers < 3) {
    plane.message = "no plane found among the road points";
    return plane;
  }
  // Two rounds of least squares on the inliers of the current plane.
  Eigen::Vector3d normal = best_normal;
  double distance = best_distance;
  std::vector<Eigen::Vector3d> inliers;
  for (int pass = 0; pass < 2; ++pass) {
    inliers.clear();
    for (const auto& p : points) {
      if (std::abs(normal.dot(p) + distance) <= options.inlier_distance_m) inliers.push_back(p);
    }
    // Oriented so that the camera (the origin) lies on the plane's positive side.
    const std::optional<FittedPlane> fitted = FitPlane(inliers, -Eigen::Vector3d::UnitY());
    if (!fitted) break;
    normal = fitted->normal;
    distance = fitted->d;
    if (distance < 0.0) {
      normal = -normal;
      distance = -distance;
    }
  }
  double sum_sq = 0.0;
  int count = 0;
  for (const auto& p : points) {
    const double e = normal.dot(p) + distance;
    if (std::abs(e) > options.inlier_distance_m) continue;
    sum_sq += e * e;
    ++count;
  }
  plane.found = true;
  plane.normal = normal;
  plane.distance_m = distance;
  plane.inliers = count;
  plane.rms_m = count > 0 ? std::sqrt(sum_sq / count) : 0.0;
  return plane;
}

}  // namespace roadcalib
