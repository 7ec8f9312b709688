// The road plane M in the camera frame from the disparity of the road mask (the paper's section
// IV-A-4), by RANSAC with a least-squares refinement.
//
// Convention (used by the plane cost, eq. 10): M = (n, d) with n a unit vector in frame `cam`
// and n . p_cam + d = 0 for points p_cam on the road; n points up out of the road, towards the
// camera, so d > 0 is the camera's height above the road and n . p_cam + d is the signed height
// of a point above the road (positive above it).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>

#include "render/camera/stereo_rig.h"

namespace roadcalib {

struct RoadPlaneOptions {
  int max_points = 20000;           // road pixels used, taken on a regular subsampling grid
  double max_depth_m = 25.0;        // farther points are too noisy (depth error grows as z^2)
  int ransac_iterations = 200;
  double inlier_distance_m = 0.04;  // point-to-plane distance of a RANSAC inlier, metres
  int min_points = 200;             // fewer road points: no plane
  std::uint64_t seed = 1;
  bool Check() const;
};

struct RoadPlane {
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d(0.0, -1.0, 0.0);  // n, unit, in frame `cam`
  double distance_m = 0.0;                                   // d: the camera height, metres
  int points = 0;            // road points triangulated
  int inliers = 0;           // of them, within inlier_distance_m of the plane
  double rms_m = 0.0;        // point-to-plane RMS of the inliers, metres
  std::string message;       // why no plane was found

  double SignedDistance(const Eigen::Vector3d& p_cam) const { return normal.dot(p_cam) + distance_m; }
};

// Triangulates the road pixels (mask 255, disparity > 0): z = f B / d, x = (u - cx) z / fx,
// y = (v - cy) z / fy, and fits M.
RoadPlane FitRoadPlane(const cv::Mat& disparity, const cv::Mat& road_mask, const StereoRig& rig,
                       const RoadPlaneOptions& options);

}  // namespace roadcalib
