#include "report/overlay.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace roadcalib {

cv::Mat DrawPointOverlay(const cv::Mat& image, const PinholeCamera& camera,
                         const std::vector<Eigen::Vector3f>& points_cam,
                         const std::vector<float>& values, const OverlayOptions& options) {
  if (!options.Check()) throw std::invalid_argument("DrawPointOverlay: invalid options");
  if (points_cam.size() != values.size()) {
    throw std::invalid_argument("DrawPointOverlay: one value per point is needed");
  }
  if (image.cols != camera.width || image.rows != camera.height) {
    throw std::invalid_argument("DrawPointOverlay: image size differs from the camera model");
  }
  cv::Mat canvas;
  if (image.channels() == 1) {
    cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
  } else {
    canvas = image.clone();
  }
  // The turbo colour map as a 256-entry lookup table.
  cv::Mat ramp(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) ramp.at<uchar>(0, i) = static_cast<uchar>(i);
  cv::Mat lut;
  cv::applyColorMap(ramp, lut, cv::COLORMAP_TURBO);

  std::vector<std::size_t> order(points_cam.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return points_cam[a].z() > points_cam[b].z(); });
  for (const std::size_t i : order) {
    const auto uv = camera.Project(points_cam[i].cast<double>(), options.min_depth_m);
    if (!uv || !camera.Contains(*uv)) continue;
    const double s = std::clamp((values[i] - options.value_min) /
                                    (options.value_max - options.value_min), 0.0, 1.0);
    const cv::Vec3b colour = lut.at<cv::Vec3b>(0, static_cast<int>(s * 255.0 + 0.5));
    const cv::Point centre(static_cast<int>(std::lround(uv->x())),
                           static_cast<int>(std::lround(uv->y())));
    if (options.point_radius_px == 0) {
      canvas.at<cv::Vec3b>(centre) = colour;
    } else {
      cv::circle(canvas, centre, options.point_radius_px, colour, cv::FILLED, cv::LINE_8);
    }
  }
  return canvas;
}

}  // namespace roadcalib
