// The image side of the costs for one selected image: what the stereo analysis found (grey
// image, road mask, road plane M) prepared once per pyramid level, so that a cost evaluation
// only renders and compares.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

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
  // The scene as stereo triangulates it, frame `cam` (TriangulateStereoPoints); empty: the
  // geometry cost skips the image.
  std::vector<Eigen::Vector3f> stereo_points_cam;
};

struct CostLevelOptions {
  double scale = 0.5;            // of the camera resolution
  double blur_sigma_px = 0.0;    // Gaussian blur of both images at this level (coarse levels)
  double canny_low = 30.0;       // Canny thresholds on 8-bit images
  double canny_high = 90.0;
  double max_edge_distance_px = 20.0;  // distance-transform values are clipped here (level px)
  // Camera edges of the road's paint only (MarkingResponse below) instead of Canny of the grey
  // image: on a real road Canny finds the asphalt's grain and the shadows' borders everywhere,
  // so that every LiDAR edge lies near a camera edge wherever it falls, and the nearest shadow
  // pulls the pose.
  bool marking_edges = false;
  // The paint mask itself as the camera's "edges" (EdgeAlignmentOptions::Edges::kPaint): G is
  // the distance to the paint, 0 on it. Takes precedence over marking_edges.
  bool marking_regions = false;
  double marking_contrast = 40.0;  // grey levels a marking stands above the opening
  int min_marking_px = 6;          // smaller bright specks (the asphalt's grain) are not paint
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

// Bright, thin structures across each row (paint on asphalt): the grey image less its opening
// by a horizontal line wider than a marking at that row. A marking of width W at depth Z is
// f W / Z pixels wide, and the road at that depth lies f h / Z below the principal point (h the
// camera's height), so widths grow with v - cy: the line is a quarter of v - cy long (markings up
// to about 0.4 m wide for a camera 1.6 m up), 5 px at least. Shadows and patches of repair, wider
// than the line or darker than their surround, leave nothing.
cv::Mat MarkingResponse(const cv::Mat& grey, double cy);

// Where MarkingResponse exceeds the marking contrast, less the specks of fewer than
// min_marking_px pixels: 255 on paint, 0 elsewhere.
cv::Mat MarkingMask(const cv::Mat& grey, double cy, const CostLevelOptions& options);

CostLevelImage PrepareCostLevel(const CostImage& image, const PinholeCamera& camera,
                                const CostLevelOptions& options);

}  // namespace roadcalib
