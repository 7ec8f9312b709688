#include "calib/stereo/stereo_drawing.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <opencv2/imgproc.hpp>

namespace roadcalib {

namespace {

const cv::Scalar kRed(0, 0, 255);
const cv::Scalar kGreen(0, 220, 0);
const cv::Scalar kBlue(255, 128, 0);
const cv::Scalar kYellow(0, 230, 255);
const cv::Scalar kWhite(255, 255, 255);

cv::Mat ToBgr(const cv::Mat& grey) {
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

cv::Point ToPoint(const Eigen::Vector2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

void DrawHorizon(const RoadProfile& profile, cv::Mat* canvas) {
  if (!profile.found) return;
  const int v = static_cast<int>(std::lround(profile.horizon_v));
  cv::line(*canvas, cv::Point(0, v), cv::Point(canvas->cols - 1, v), kYellow, 1, cv::LINE_AA);
}

// The plot inside a white frame with axes: ticks and labels of the disparity (x, `column_scale`
// canvas pixels per disparity pixel) below it and of the image row (y) to its left.
cv::Mat WithVDisparityAxes(const cv::Mat& plot, int column_scale) {
  constexpr int kLeft = 40, kBottom = 40, kTop = 24, kRight = 20;
  const cv::Scalar black(0, 0, 0);
  cv::Mat framed;
  cv::copyMakeBorder(plot, framed, kTop, kBottom, kLeft, kRight, cv::BORDER_CONSTANT, kWhite);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const double scale = 0.4;
  const int disparity_step = plot.cols / column_scale > 200 ? 50 : 20;
  for (int d = 0; d * column_scale + 16 < plot.cols + kRight; d += disparity_step) {
    const int x = kLeft + d * column_scale;
    cv::line(framed, cv::Point(x, kTop + plot.rows), cv::Point(x, kTop + plot.rows + 4), black);
    cv::putText(framed, std::to_string(d), cv::Point(x - 8, kTop + plot.rows + 17), font, scale,
                black, 1, cv::LINE_AA);
  }
  cv::putText(framed, "disparity [px]", cv::Point(kLeft + plot.cols / 2 - 45, framed.rows - 6),
              font, scale, black, 1, cv::LINE_AA);
  for (int v = 0; v < plot.rows; v += 100) {
    cv::line(framed, cv::Point(kLeft - 4, kTop + v), cv::Point(kLeft, kTop + v), black);
    cv::putText(framed, std::to_string(v), cv::Point(kLeft - 30, kTop + v + 4), font, scale,
                black, 1, cv::LINE_AA);
  }
  cv::putText(framed, "image row v [px]", cv::Point(4, kTop - 10), font, scale, black, 1,
              cv::LINE_AA);
  cv::rectangle(framed, cv::Rect(kLeft - 1, kTop - 1, plot.cols + 2, plot.rows + 2), black);
  return framed;
}

}  // namespace

cv::Mat DrawVDisparity(const cv::Mat& v_disparity, const RoadProfile& profile, int column_scale) {
  cv::Mat counts;
  v_disparity.convertTo(counts, CV_32F);
  cv::log(counts + 1.0f, counts);
  double max_value = 0.0;
  cv::minMaxLoc(counts, nullptr, &max_value);
  cv::Mat grey;
  counts.convertTo(grey, CV_8U, max_value > 0.0 ? 255.0 / max_value : 0.0);
  cv::resize(grey, grey, cv::Size(grey.cols * column_scale, grey.rows), 0, 0, cv::INTER_NEAREST);
  cv::Mat canvas = ToBgr(grey);
  DrawHorizon(profile, &canvas);
  if (profile.found) {
    const double v0 = std::max(0.0, profile.horizon_v);
    const double v1 = canvas.rows - 1;
    const auto at = [&](double v) {
      return cv::Point(static_cast<int>(std::lround(profile.DisparityAt(v) * column_scale)),
                       static_cast<int>(std::lround(v)));
    };
    cv::line(canvas, at(v0), at(v1), kRed, 1, cv::LINE_AA);
  }
  return WithVDisparityAxes(canvas, column_scale);
}

cv::Mat DrawRoadMask(const cv::Mat& image, const cv::Mat& road_mask, const RoadProfile& profile) {
  cv::Mat canvas = ToBgr(image);
  cv::Mat tint(canvas.size(), CV_8UC3, cv::Scalar(0, 255, 0));
  cv::Mat blended;
  cv::addWeighted(canvas, 0.6, tint, 0.4, 0.0, blended);
  blended.copyTo(canvas, road_mask);
  DrawHorizon(profile, &canvas);
  return canvas;
}

cv::Mat DrawVanishingPoint(const cv::Mat& image, const ImageAnalysis& analysis, double rho1_deg) {
  cv::Mat canvas = ToBgr(image);
  DrawHorizon(analysis.profile, &canvas);
  const VanishingPoint& vp = analysis.vanishing;
  for (const LineSegment& segment : analysis.segments) {
    const bool votes = vp.found && SegmentAngleDeg(segment, vp.point) <= rho1_deg;
    if (votes) {  // the voter's extension towards p_van, faint
      cv::line(canvas, ToPoint(segment.Center()), ToPoint(vp.point), cv::Scalar(0, 120, 0), 1,
               cv::LINE_AA);
    }
  }
  for (const LineSegment& segment : analysis.segments) {
    const bool votes = vp.found && SegmentAngleDeg(segment, vp.point) <= rho1_deg;
    cv::line(canvas, ToPoint(segment.start), ToPoint(segment.end), votes ? kGreen : kBlue, 2,
             cv::LINE_AA);
  }
  if (analysis.road_found) cv::rectangle(canvas, vp.window, kWhite, 1);
  if (vp.found) {
    const cv::Point p = ToPoint(vp.point);
    cv::drawMarker(canvas, p, kRed, cv::MARKER_CROSS, 15, 2);
    cv::circle(canvas, p, 6, kRed, 1, cv::LINE_AA);
  }
  char caption[160];
  std::snprintf(caption, sizeof(caption), "frame %d  U_van %.1f  voting lines %d  U_I %.1f",
                analysis.frame_index, vp.confidence, vp.voting_lines, analysis.utility);
  const double scale = std::max(0.4, canvas.cols / 1600.0);
  cv::putText(canvas, caption, cv::Point(8, static_cast<int>(20 * scale / 0.5)),
              cv::FONT_HERSHEY_SIMPLEX, scale, kYellow, 1, cv::LINE_AA);
  return canvas;
}

cv::Mat DrawDisparity(const cv::Mat& disparity, float max_disparity) {
  cv::Mat scaled;
  disparity.convertTo(scaled, CV_8U, 255.0 / std::max(1.0f, max_disparity));
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), disparity <= 0.0f);
  return colour;
}

}  // namespace roadcalib
