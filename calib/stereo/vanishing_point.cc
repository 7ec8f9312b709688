#include "calib/stereo/vanishing_point.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/common/angles.h"

namespace roadcalib {

bool SegmentOptions::Check() const {
  return min_length_px >= 0.0 && min_mask_fraction >= 0.0 && min_mask_fraction <= 1.0 &&
         mask_margin_px >= 0 && min_angle_from_horizontal_deg >= 0.0 &&
         min_angle_from_horizontal_deg < 90.0;
}

bool VanishingPointOptions::Check() const {
  return window_width_fraction > 0.0 && window_height_fraction > 0.0 && rho1_deg > 0.0 &&
         rho1_deg < 90.0 && max_weight > 0.0 && step_px >= 1;
}

std::vector<LineSegment> DetectRoadSegments(const cv::Mat& image, const cv::Mat& road_mask,
                                            const SegmentOptions& options) {
  if (!options.Check()) throw std::invalid_argument("DetectRoadSegments: invalid SegmentOptions");
  if (image.type() != CV_8UC1 || road_mask.type() != CV_8UC1 || image.size() != road_mask.size()) {
    throw std::invalid_argument("DetectRoadSegments: needs an 8-bit grey image and a mask of its size");
  }
  std::vector<LineSegment> segments;
  // LSD only runs over the rows that hold road (the band of the mask), for speed.
  cv::Mat rows_with_road;
  cv::reduce(road_mask, rows_with_road, 1, cv::REDUCE_MAX);
  int top = -1, bottom = -1;
  for (int v = 0; v < rows_with_road.rows; ++v) {
    if (rows_with_road.at<std::uint8_t>(v) == 0) continue;
    if (top < 0) top = v;
    bottom = v;
  }
  if (top < 0) return segments;
  top = std::max(0, top - 2);
  bottom = std::min(image.rows - 1, bottom + 2);
  cv::Mat mask = road_mask;
  if (options.mask_margin_px > 0) {
    const int k = 2 * options.mask_margin_px + 1;
    cv::erode(road_mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  }
  const double min_slope = std::tan(options.min_angle_from_horizontal_deg / kRadToDeg);
  const cv::Mat band = image.rowRange(top, bottom + 1);
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> lines;
  lsd->detect(band, lines);
  for (const cv::Vec4f& line : lines) {
    LineSegment segment;
    segment.start = Eigen::Vector2d(line[0], line[1] + top);
    segment.end = Eigen::Vector2d(line[2], line[3] + top);
    const double length = segment.Length();
    if (length < options.min_length_px) continue;
    const Eigen::Vector2d direction = segment.end - segment.start;
    if (std::abs(direction.y()) < min_slope * std::abs(direction.x())) continue;
    const int samples = std::max(2, static_cast<int>(length));
    int on_road = 0;
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Vector2d p = segment.start + (segment.end - segment.start) * (double(i) / samples);
      const int u = static_cast<int>(std::lround(p.x()));
      const int v = static_cast<int>(std::lround(p.y()));
      if (u >= 0 && v >= 0 && u < mask.cols && v < mask.rows && mask.at<std::uint8_t>(v, u)) {
        ++on_road;
      }
    }
    if (on_road >= options.min_mask_fraction * (samples + 1)) segments.push_back(segment);
  }
  return segments;
}

double SegmentAngleDeg(const LineSegment& segment, const Eigen::Vector2d& p) {
  const Eigen::Vector2d direction = segment.end - segment.start;
  const Eigen::Vector2d to_p = p - segment.Center();
  if (to_p.squaredNorm() < 1e-12 || direction.squaredNorm() < 1e-12) return 90.0;
  const double cross = std::abs(direction.x() * to_p.y() - direction.y() * to_p.x());
  const double dot = std::abs(direction.dot(to_p));
  return std::atan2(cross, dot) * kRadToDeg;
}

VanishingPoint VoteVanishingPoint(const std::vector<LineSegment>& segments, double horizon_v,
                                  const cv::Size& image_size,
                                  const VanishingPointOptions& options) {
  if (!options.Check()) {
    throw std::invalid_argument("VoteVanishingPoint: invalid VanishingPointOptions");
  }
  VanishingPoint result;
  const int width = std::max(1, static_cast<int>(std::lround(options.window_width_fraction * image_size.width)));
  const int height = std::max(1, static_cast<int>(std::lround(options.window_height_fraction * image_size.height)));
  const double centre_u = 0.5 * (image_size.width - 1);
  result.window = cv::Rect(static_cast<int>(std::lround(centre_u - 0.5 * width)),
                           static_cast<int>(std::lround(horizon_v - 0.5 * height)), width, height);
  const int step = options.step_px;
  const int cols = (width + step - 1) / step;
  const int rows = (height + step - 1) / step;
  cv::Mat votes = cv::Mat::zeros(rows, cols, CV_64F);  // R_van
  const double tan_rho1 = std::tan(options.rho1_deg / kRadToDeg);
  // Eq. 4 for each segment over the window. A pixel p votes when the angle between c_i -> p and
  // the segment is at most rho1: |cross| <= tan(rho1) |dot|, then 1 / alpha, capped.
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      double* row = votes.ptr<double>(r);
      const double v = result.window.y + r * step;
      for (const LineSegment& segment : segments) {
        Eigen::Vector2d direction = segment.end - segment.start;
        direction.normalize();
        const Eigen::Vector2d c = segment.Center();
        const double dy = v - c.y();
        for (int k = 0; k < cols; ++k) {
          const double dx = result.window.x + k * step - c.x();
          const double cross = std::abs(direction.x() * dy - direction.y() * dx);
          const double dot = std::abs(direction.x() * dx + direction.y() * dy);
          if (cross > tan_rho1 * dot || dot <= 0.0) continue;
          const double alpha_deg = std::atan2(cross, dot) * kRadToDeg;
          row[k] += alpha_deg > 0.0 ? std::min(1.0 / alpha_deg, options.max_weight)
                                    : options.max_weight;
        }
      }
    }
  });
  double best = 0.0;
  cv::Point best_at;
  cv::minMaxLoc(votes, nullptr, &best, nullptr, &best_at);
  if (best <= 0.0) return result;
  result.found = true;
  result.point = Eigen::Vector2d(result.window.x + best_at.x * step, result.window.y + best_at.y * step);
  result.confidence = best;  // eq. 6
  for (const LineSegment& segment : segments) {
    if (SegmentAngleDeg(segment, result.point) <= options.rho1_deg) ++result.voting_lines;
  }
  return result;
}

}  // namespace roadcalib
