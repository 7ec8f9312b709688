#include "calib/cost/edge_alignment_cost.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace roadcalib {

namespace {

// Normalised convolution: blur(I * valid) / blur(valid), so empty pixels do not darken the
// render's intensity.
cv::Mat SmoothOverValid(const RenderedView& view, double sigma) {
  // A view that was not drawn (no image term needs it) has nothing to smooth.
  if (view.intensity.empty() || !(sigma > 0)) return view.intensity.clone();
  cv::Mat valid, weighted, weight, smooth;
  view.valid.convertTo(valid, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(view.intensity, weighted, cv::Size(), sigma);
  cv::GaussianBlur(valid, weight, cv::Size(), sigma);
  cv::divide(weighted, cv::max(weight, 1e-3), smooth);
  return smooth;
}

// Canny's binary edges or the gradient ramp of the smoothed render (EdgeAlignmentOptions).
cv::Mat GradientOrCannyEdges(const cv::Mat& smooth, const EdgeAlignmentOptions& options) {
  cv::Mat edges;
  if (options.edges == EdgeAlignmentOptions::Edges::kCanny) {
    cv::Mat intensity, binary;
    smooth.convertTo(intensity, CV_8U, 255.0);
    cv::Canny(intensity, binary, options.lidar_canny_low, options.lidar_canny_high);
    binary.convertTo(edges, CV_32F, 1.0 / 255.0);
    return edges;
  }
  cv::Mat gx, gy, magnitude;
  // Sobel's 3x3 kernel sums to 8x the central difference: divided back to intensity per px.
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(gx, gy, magnitude);
  const double span = options.gradient_high - options.gradient_low;
  magnitude.convertTo(edges, CV_32F, 1.0 / span, -options.gradient_low / span);
  return cv::min(cv::max(edges, 0.0), 1.0);
}

}  // namespace

cv::Mat SmoothedRenderIntensity(const RenderedView& view, const CostLevelImage& image,
                                const EdgeAlignmentOptions& options) {
  return SmoothOverValid(view, std::hypot(options.lidar_smoothing_px, image.options.blur_sigma_px));
}

cv::Mat LidarEdgeWeights(const RenderedView& view, const cv::Mat& smoothed_intensity,
                         const CostLevelImage& image, const EdgeAlignmentOptions& options) {
  const bool paint = options.edges == EdgeAlignmentOptions::Edges::kPaint;
  // Paint is found over the valid pixels only (the smoothing and its surroundings both are), so
  // the render's empty pixels leave no false paint beside them, and eroding around them would
  // drop the paint between the thin gaps of a real road's render.
  const int border_px = paint ? 0 : options.border_px;
  cv::Mat edges;
  if (paint) {
    const cv::Mat background = SmoothOverValid(view, options.paint_background_px * image.options.scale);
    const double span = options.paint_high - options.paint_low;
    cv::Mat above = smoothed_intensity - background;
    above.convertTo(edges, CV_32F, 1.0 / span, -options.paint_low / span);
    edges = cv::min(cv::max(edges, 0.0), 1.0);
  } else {
    edges = GradientOrCannyEdges(smoothed_intensity, options);
  }
  cv::Mat covered = view.valid;
  if (options.gap_close_px > 0) {
    const int size = 2 * options.gap_close_px + 1;
    cv::morphologyEx(view.valid, covered, cv::MORPH_CLOSE, cv::Mat::ones(size, size, CV_8U));
  }
  cv::Mat keep;
  if (border_px > 0) {
    cv::erode(covered, keep, cv::Mat::ones(2 * border_px + 1, 2 * border_px + 1, CV_8U));
  } else {
    keep = covered.clone();
  }
  cv::bitwise_and(keep, image.edge_region, keep);
  cv::Mat kept = cv::Mat::zeros(edges.size(), CV_32F);
  edges.copyTo(kept, keep);
  return kept;
}

cv::Mat LidarEdgeWeights(const RenderedView& view, const CostLevelImage& image,
                         const EdgeAlignmentOptions& options) {
  return LidarEdgeWeights(view, SmoothedRenderIntensity(view, image, options), image, options);
}

cv::Mat LidarEdges(const RenderedView& view, const CostLevelImage& image,
                   const EdgeAlignmentOptions& options) {
  cv::Mat edges;
  LidarEdgeWeights(view, image, options).convertTo(edges, CV_8U, 255.0);
  return edges;
}

PaintDistance MeasurePaintDistance(const RenderedView& view, const CostLevelImage& image,
                                   const EdgeAlignmentOptions& options) {
  PaintDistance measure;
  if (view.intensity.empty() || image.grey.empty()) return measure;
  cv::Mat camera_paint = cv::Mat::zeros(image.grey.size(), CV_8U);
  MarkingMask(image.grey, image.camera.cy, image.options).copyTo(camera_paint, image.edge_region);
  measure.camera_paint_pixels = static_cast<std::size_t>(cv::countNonZero(camera_paint));
  EdgeAlignmentOptions paint = options;
  paint.edges = EdgeAlignmentOptions::Edges::kPaint;
  const cv::Mat lidar_paint = LidarEdgeWeights(view, image, paint) >= 0.5F;
  measure.lidar_paint_pixels = static_cast<std::size_t>(cv::countNonZero(lidar_paint));
  if (!measure.Measured()) return measure;
  // From each pixel of the image's paint to the nearest of the render's: the image's paint is
  // the reliable side (the render's also holds bright kerbs, cars and lonely returns, which would
  // rule a median from it at any extrinsic).
  cv::Mat distance;
  cv::distanceTransform(lidar_paint == 0, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double to_camera_px = 1.0 / image.options.scale;
  std::vector<double> distances;
  distances.reserve(measure.camera_paint_pixels);
  for (int v = 0; v < camera_paint.rows; ++v) {
    const std::uint8_t* p = camera_paint.ptr<std::uint8_t>(v);
    const float* d = distance.ptr<float>(v);
    for (int u = 0; u < camera_paint.cols; ++u) {
      if (p[u] > 0) distances.push_back(std::min(d[u] * to_camera_px, kMaxPaintDistancePx));
    }
  }
  const auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), middle, distances.end());
  measure.median_px = *middle;
  measure.clipped = *middle >= kMaxPaintDistancePx;
  return measure;
}

EdgeAlignmentCost::EdgeAlignmentCost(EdgeAlignmentOptions options) : options_(options) {
  if (!options_.Check()) throw std::invalid_argument("EdgeAlignmentCost: invalid options");
}

std::optional<double> EdgeAlignmentCost::Evaluate(const CostInput& input) const {
  const cv::Mat edges = LidarEdgeWeights(input.view, input.smoothed_intensity, input.image, options_);
  double sum = 0.0;
  double weight = 0.0;
  for (int v = 0; v < edges.rows; ++v) {
    const float* e = edges.ptr<float>(v);
    const float* g = input.image.edge_distance_px.ptr<float>(v);
    for (int u = 0; u < edges.cols; ++u) {
      sum += e[u] * g[u];
      weight += e[u];
    }
  }
  if (weight < options_.min_edge_pixels) return std::nullopt;
  return options_.normalise ? sum / weight : sum;
}

double EdgeAlignmentCost::WorstValue(const CostLevelImage& image) const {
  // Every LiDAR edge as far from the camera's as the clipping allows; the raw form as if there
  // were as many LiDAR edges as camera edges.
  const double worst = image.options.max_edge_distance_px;
  return options_.normalise ? worst : worst * cv::countNonZero(image.camera_edges);
}

const char* ToString(EdgeAlignmentOptions::Edges edges) {
  switch (edges) {
    case EdgeAlignmentOptions::Edges::kCanny: return "canny";
    case EdgeAlignmentOptions::Edges::kPaint: return "paint";
    case EdgeAlignmentOptions::Edges::kGradientRamp: break;
  }
  return "gradient";
}

std::optional<EdgeAlignmentOptions::Edges> EdgesFromString(const std::string& name) {
  for (const auto edges :
       {EdgeAlignmentOptions::Edges::kGradientRamp, EdgeAlignmentOptions::Edges::kCanny,
        EdgeAlignmentOptions::Edges::kPaint}) {
    if (name == ToString(edges)) return edges;
  }
  return std::nullopt;
}

}  // namespace roadcalib
