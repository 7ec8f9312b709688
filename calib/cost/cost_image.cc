#include "calib/cost/cost_image.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace roadcalib {

CostLevelImage PrepareCostLevel(const CostImage& image, const PinholeCamera& camera,
                                const CostLevelOptions& options) {
  if (!options.Check()) throw std::invalid_argument("PrepareCostLevel: invalid options");
  CostLevelImage level;
  level.source = &image;
  level.options = options;
  level.camera = camera.Scaled(options.scale);
  const cv::Size size(level.camera.width, level.camera.height);
  cv::resize(image.grey, level.grey, size, 0, 0, cv::INTER_AREA);
  if (options.blur_sigma_px > 0) {
    cv::GaussianBlur(level.grey, level.grey, cv::Size(), options.blur_sigma_px);
  }
  cv::resize(image.road_mask, level.road_mask, size, 0, 0, cv::INTER_NEAREST);

  // Eq. 8: camera edges of the road-masked image and their distance transform. The mask's own
  // border is not an edge of the road's paint: edges are kept inside the eroded mask only, and
  // so are the LiDAR's (edge_alignment_cost.cc), or a LiDAR edge near the border (a curb, an edge
  // line) would meet no camera edge and pull the pose sideways.
  cv::Mat edges;
  cv::Canny(level.grey, edges, options.canny_low, options.canny_high);
  cv::erode(level.road_mask, level.edge_region, cv::Mat::ones(5, 5, CV_8U));
  level.camera_edges = cv::Mat::zeros(size, CV_8U);
  edges.copyTo(level.camera_edges, level.edge_region);
  cv::Mat not_edges = level.camera_edges == 0;
  cv::distanceTransform(not_edges, level.edge_distance_px, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::min(level.edge_distance_px, options.max_edge_distance_px, level.edge_distance_px);

  // Render a little beyond the road mask so that discs near its border are drawn whole.
  cv::dilate(image.road_mask, level.render_region, cv::Mat::ones(15, 15, CV_8U));
  return level;
}

}  // namespace roadcalib
