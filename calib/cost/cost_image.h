// The image side of the costs for one selected image: what the stereo analysis found (grey
// image, road mask, road plane M) prepared once per pyramid level, so that a cost evaluation
// only renders and compares.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "render/camera/pinhole_camera.h"

namespace roadcalib {

struct RoadPlaneModel {  // M = (n, d) in frame `cam`: n . p_cam + d = 0 on the road, n up
  Eigen::Vector3d normal = Eigen::Vector3d(0.0, -1.0, 0.0);
  double distance_m = 0.0;
};

struct CostImage {
  int frame_index = 0;
  Eigen::Isometry3d T_vehicle_world = Eigen::Isometry3d::Identity();  // odometry at the image
  cv::Mat grey;       // CV_8U, camera size
  cv::Mat road_mask;  // CV_8U, camera size, 255 on road (stereo road detection)
  std::optional<RoadPlaneModel> plane;  // from stereo; none: the plane cost skips the image
};

struct CostLevelOptions {
  double scale = 0.5;            // of the camera resolution
  double blur_sigma_px = 0.0;    // Gaussian blur of both images at this level (coarse levels)
  double canny_low = 30.0;       // Canny thresholds on 8-bit images
  double canny_high = 90.0;
  double max_edge_distance_px = 20.0;  // distance-transform values are clipped here (level px)
  bool Check() const {
    return scale > 0 && scale <= 1 && blur_sigma_px >= 0 && canny_high >= canny_low &&
           max_edge_distance_px > 0;
  }
};

// One image prepared for one pyramid level.
struct CostLevelImage {
  const CostImage* source = nullptr;
  PinholeCamera camera;       // the scaled camera
  CostLevelOptions options;
  cv::Mat grey;               // CV_8U, blurred, scaled
  cv::Mat road_mask;          // CV_8U, scaled
  cv::Mat edge_region;        // CV_8U, scaled: the road mask eroded by 2 px, where edges count
  cv::Mat camera_edges;       // CV_8U, Canny of the road-masked grey image (eq. 8's E_{S_L})
  cv::Mat edge_distance_px;   // CV_32F, G_{S_L}: distance to the nearest camera edge, clipped
  cv::Mat render_region;      // CV_8U at full camera size: the dilated road mask, where to render
};

CostLevelImage PrepareCostLevel(const CostImage& image, const PinholeCamera& camera,
                                const CostLevelOptions& options);

}  // namespace roadcalib
