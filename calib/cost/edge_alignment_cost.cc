#include "calib/cost/edge_alignment_cost.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <stdexcept>

namespace roadcalib {

cv::Mat LidarEdges(const RenderedView& view, const CostLevelImage& image,
                   const EdgeAlignmentOptions& options) {
  const int border_px = options.border_px;
  // Normalised convolution: blur(I * valid) / blur(valid), so empty pixels do not darken edges.
  const double sigma = std::hypot(options.lidar_smoothing_px, image.options.blur_sigma_px);
  cv::Mat smooth = view.intensity;
  if (sigma > 0) {
    cv::Mat valid, weighted, weight;
    view.valid.convertTo(valid, CV_32F, 1.0 / 255.0);
    cv::GaussianBlur(view.intensity, weighted, cv::Size(), sigma);
    cv::GaussianBlur(valid, weight, cv::Size(), sigma);
    cv::divide(weighted, cv::max(weight, 1e-3), smooth);
  }
  cv::Mat intensity;
  smooth.convertTo(intensity, CV_8U, 255.0);
  cv::Mat edges;
  cv::Canny(intensity, edges, options.lidar_canny_low, options.lidar_canny_high);
  cv::Mat keep;
  if (border_px > 0) {
    cv::erode(view.valid, keep, cv::Mat::ones(2 * border_px + 1, 2 * border_px + 1, CV_8U));
  } else {
    keep = view.valid.clone();
  }
  cv::bitwise_and(keep, image.road_mask, keep);
  cv::Mat kept = cv::Mat::zeros(edges.size(), CV_8U);
  edges.copyTo(kept, keep);
  return kept;
}

EdgeAlignmentCost::EdgeAlignmentCost(EdgeAlignmentOptions options) : options_(options) {
  if (!options_.Check()) throw std::invalid_argument("EdgeAlignmentCost: invalid options");
}

std::optional<double> EdgeAlignmentCost::Evaluate(const CostInput& input) const {
  const cv::Mat edges = LidarEdges(input.view, input.image, options_);
  double sum = 0.0;
  int count = 0;
  for (int v = 0; v < edges.rows; ++v) {
    const std::uint8_t* e = edges.ptr<std::uint8_t>(v);
    const float* g = input.image.edge_distance_px.ptr<float>(v);
    for (int u = 0; u < edges.cols; ++u) {
      if (e[u]) {
        sum += g[u];
        ++count;
      }
    }
  }
  if (count < options_.min_edge_pixels) return std::nullopt;
  return options_.normalise ? sum / count : sum;
}

double EdgeAlignmentCost::WorstValue(const CostLevelImage& image) const {
  // Every LiDAR edge as far from the camera's as the clipping allows; the raw form as if there
  // were as many LiDAR edges as camera edges.
  const double worst = image.options.max_edge_distance_px;
  return options_.normalise ? worst : worst * cv::countNonZero(image.camera_edges);
}

}  // namespace roadcalib
