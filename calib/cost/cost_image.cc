#include "calib/cost/cost_image.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace roadcalib {

cv::Mat MarkingResponse(const cv::Mat& grey, double cy) {
  constexpr int kMinWidth = 5;
  const auto width_at = [&](int v) {
    return std::max(kMinWidth, static_cast<int>(0.25 * (v - cy)) | 1);
  };
  // Openings at widths growing by half each time; each row takes the narrowest one that is
  // at least its own width.
  std::vector<int> widths = {kMinWidth};
  while (widths.back() < width_at(grey.rows - 1)) {
    widths.push_back(static_cast<int>(widths.back() * 1.5) | 1);
  }
  cv::Mat response(grey.size(), CV_8U, cv::Scalar(0));
  for (const int w : widths) {
    cv::Mat opened;
    cv::morphologyEx(grey, opened, cv::MORPH_OPEN, cv::Mat::ones(1, w, CV_8U), cv::Point(-1, -1), 1,
                     cv::BORDER_REPLICATE);
    const int previous = w == widths.front() ? 0 : widths[static_cast<std::size_t>(
                                                        std::find(widths.begin(), widths.end(), w) -
                                                        widths.begin() - 1)];
    for (int v = 0; v < grey.rows; ++v) {
      const int needed = width_at(v);
      if (needed > w || (w != widths.front() && needed <= previous)) continue;
      cv::subtract(grey.row(v), opened.row(v), response.row(v));
    }
  }
  return response;
}

cv::Mat MarkingMask(const cv::Mat& grey, double cy, const CostLevelOptions& options) {
  cv::Mat mask = MarkingResponse(grey, cy) > options.marking_contrast;
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const int label = labels.at<int>(v, u);
      if (label > 0 && label < count &&
          stats.at<int>(label, cv::CC_STAT_AREA) < options.min_marking_px) {
        mask.at<std::uint8_t>(v, u) = 0;
      }
    }
  }
  return mask;
}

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
  if (options.marking_regions) {
    edges = MarkingMask(level.grey, level.camera.cy, options);
  } else if (options.marking_edges) {
    cv::Canny(MarkingMask(level.grey, level.camera.cy, options), edges, 1, 1);
  } else {
    cv::Canny(level.grey, edges, options.canny_low, options.canny_high);
  }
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
