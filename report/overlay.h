// Overlays of LiDAR points on camera images: the picture a person checks a calibration with.
#pragma once

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "render/camera/pinhole_camera.h"

namespace roadcalib {

struct OverlayOptions {
  int point_radius_px = 1;
  double min_depth_m = 0.5;   // points nearer than this are not drawn
  double value_min = 0.0;     // values mapped to the colour map's ends
  double value_max = 1.0;
  // A colour bar in the top-left corner naming what the colours mean (`legend` above the bar,
  // `low_label` and `high_label` at its ends); none when `legend` is empty.
  std::string legend;
  std::string low_label = "low";
  std::string high_label = "high";
  bool Check() const { return point_radius_px >= 0 && value_max > value_min && min_depth_m > 0; }
};

// Draws each point (camera frame) whose projection lands in the image as a dot coloured by its
// value through the turbo colour map, over a BGR copy of `image` (grey or BGR, camera-sized).
// Far points are drawn first so near ones stay on top; the colour bar (options.legend) last.
cv::Mat DrawPointOverlay(const cv::Mat& image, const PinholeCamera& camera,
                         const std::vector<Eigen::Vector3f>& points_cam,
                         const std::vector<float>& values, const OverlayOptions& options = {});

}  // namespace roadcalib
