#include "render/rendered_view.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace roadcalib {

int RenderedView::ValidCount() const { return valid.empty() ? 0 : cv::countNonZero(valid); }

std::vector<std::uint32_t> RenderedView::VisiblePoints() const {
  // A mark per map index up to the largest shown, read in order: the points come out ascending
  // and once each without sorting one index per pixel (a visibility refresh sorted 200k).
  std::int32_t largest = -1;
  for (int r = 0; r < point_index.rows; ++r) {
    const std::int32_t* row = point_index.ptr<std::int32_t>(r);
    for (int c = 0; c < point_index.cols; ++c) largest = std::max(largest, row[c]);
  }
  std::vector<std::uint8_t> shown(static_cast<std::size_t>(largest + 1), 0);
  for (int r = 0; r < point_index.rows; ++r) {
    const std::int32_t* row = point_index.ptr<std::int32_t>(r);
    for (int c = 0; c < point_index.cols; ++c) {
      if (row[c] >= 0) shown[static_cast<std::size_t>(row[c])] = 1;
    }
  }
  std::vector<std::uint32_t> points;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (shown[i] != 0) points.push_back(static_cast<std::uint32_t>(i));
  }
  return points;
}

RenderedView MakeEmptyView(int width, int height) {
  RenderedView view;
  view.intensity = cv::Mat::zeros(height, width, CV_32F);
  view.depth_m = cv::Mat::zeros(height, width, CV_32F);
  view.valid = cv::Mat::zeros(height, width, CV_8U);
  view.point_index = cv::Mat(height, width, CV_32S, cv::Scalar(-1));
  return view;
}

cv::Mat ScaledRegion(const RenderOptions& options, const PinholeCamera& scaled_camera) {
  if (options.region.empty()) return {};
  if (options.region.cols == scaled_camera.width && options.region.rows == scaled_camera.height) {
    return options.region;
  }
  cv::Mat scaled;
  cv::resize(options.region, scaled, cv::Size(scaled_camera.width, scaled_camera.height), 0, 0,
             cv::INTER_NEAREST);
  return scaled;
}

}  // namespace roadcalib
