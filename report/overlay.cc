#include "report/overlay.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace roadcalib {

namespace {

// The colour map's bar with its legend over a dark box in the canvas's top-left corner.
void DrawColourBar(cv::Mat& canvas, const cv::Mat& lut, const OverlayOptions& options) {
  const int bar_width = std::min(256, canvas.cols / 4);
  const int bar_height = 10;
  const int margin = 8;
  const double font_scale = 0.45;
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  int baseline = 0;
  const cv::Size title = cv::getTextSize(options.legend, font, font_scale, 1, &baseline);
  const cv::Size low = cv::getTextSize(options.low_label, font, font_scale, 1, &baseline);
  const cv::Size high = cv::getTextSize(options.high_label, font, font_scale, 1, &baseline);
  const int box_width = std::max(bar_width, title.width) + 2 * margin;
  const int box_height = title.height + bar_height + std::max(low.height, high.height) + 4 * margin;
  if (box_width >= canvas.cols || box_height >= canvas.rows) return;  // too small to carry it
  cv::Mat box = canvas(cv::Rect(0, 0, box_width, box_height));
  box *= 0.35;  // darkened, so the white text reads over any image
  const cv::Scalar white(255, 255, 255);
  int y = margin + title.height;
  cv::putText(canvas, options.legend, cv::Point(margin, y), font, font_scale, white, 1, cv::LINE_AA);
  y += margin;
  for (int x = 0; x < bar_width; ++x) {
    const cv::Vec3b colour = lut.at<cv::Vec3b>(0, x * 255 / std::max(1, bar_width - 1));
    cv::line(canvas, cv::Point(margin + x, y), cv::Point(margin + x, y + bar_height - 1),
             cv::Scalar(colour[0], colour[1], colour[2]));
  }
  y += bar_height + margin + std::max(low.height, high.height);
  cv::putText(canvas, options.low_label, cv::Point(margin, y), font, font_scale, white, 1, cv::LINE_AA);
  cv::putText(canvas, options.high_label, cv::Point(margin + bar_width - high.width, y), font,
              font_scale, white, 1, cv::LINE_AA);
}

}  // namespace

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
  if (!options.legend.empty()) DrawColourBar(canvas, lut, options);
  return canvas;
}

}  // namespace roadcalib
