#include "calib/stereo/disparity.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace roadcalib {

bool DisparityOptions::Check() const {
  return num_disparities >= 16 && block_size >= 1 && block_size % 2 == 1 && p1_per_pixel >= 0 &&
         p2_per_pixel > p1_per_pixel && uniqueness_ratio >= 0 && speckle_window >= 0 &&
         speckle_range >= 0 && downscale >= 1 && downscale <= 8;
}

namespace {

void CheckImage(const cv::Mat& image, const char* name) {
  if (image.empty() || image.type() != CV_8UC1) {
    throw std::invalid_argument(std::string("ComputeDisparity: the ") + name +
                                " image must be non-empty 8-bit grey");
  }
}

// SGBM with `left` as the reference and its partner to the right; CV_32F, invalid < 0.
cv::Mat MatchLeftReference(const cv::Mat& left, const cv::Mat& right,
                           const DisparityOptions& options) {
  const int range_px = (options.num_disparities + options.downscale - 1) / options.downscale;
  const int num_disparities = std::max(16, (range_px + 15) / 16 * 16);
  const int area = options.block_size * options.block_size;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
      0, num_disparities, options.block_size, options.p1_per_pixel * area,
      options.p2_per_pixel * area, options.disp12_max_diff, 0, options.uniqueness_ratio,
      options.speckle_window, options.speckle_range,
      options.three_way ? cv::StereoSGBM::MODE_SGBM_3WAY : cv::StereoSGBM::MODE_SGBM);
  // SGBM leaves the first num_disparities columns unmatched; padding both images on the left
  // with black lets a pixel near the left edge match whenever its partner pixel is in view.
  cv::Mat padded_left, padded_right;
  cv::copyMakeBorder(left, padded_left, 0, 0, num_disparities, 0, cv::BORDER_CONSTANT, 0);
  cv::copyMakeBorder(right, padded_right, 0, 0, num_disparities, 0, cv::BORDER_CONSTANT, 0);
  cv::Mat padded;  // CV_16S, disparity * 16, invalid (minDisparity - 1) * 16
  sgbm->compute(padded_left, padded_right, padded);
  const cv::Mat fixed_point = padded.colRange(num_disparities, padded.cols);
  cv::Mat disparity;
  fixed_point.convertTo(disparity, CV_32F, 1.0 / 16.0);
  // Disparity 0 (no shift found at the edge of the search range) is treated as invalid too.
  cv::Mat invalid = disparity <= 0.0f;
  disparity.setTo(kInvalidDisparity, invalid);
  return disparity;
}

}  // namespace

cv::Mat ComputeDisparity(const cv::Mat& image, const cv::Mat& partner, bool partner_is_right,
                         const DisparityOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ComputeDisparity: invalid DisparityOptions");
  CheckImage(image, "calibrated camera's");
  CheckImage(partner, "partner camera's");
  if (image.size() != partner.size()) {
    throw std::invalid_argument("ComputeDisparity: the partner image's size differs");
  }
  cv::Mat reference, other;  // fresh buffers: the caller's images are never written
  if (partner_is_right) {
    reference = image;
    other = partner;
  } else {  // mirror: the calibrated (right) camera becomes a left reference
    cv::flip(image, reference, 1);
    cv::flip(partner, other, 1);
  }
  if (options.downscale > 1) {
    const double s = 1.0 / options.downscale;
    cv::Mat small_reference, small_other;
    cv::resize(reference, small_reference, cv::Size(), s, s, cv::INTER_AREA);
    cv::resize(other, small_other, cv::Size(), s, s, cv::INTER_AREA);
    reference = small_reference;
    other = small_other;
  }
  cv::Mat disparity = MatchLeftReference(reference, other, options);
  if (options.downscale > 1) {
    cv::Mat valid = disparity > 0.0f;
    disparity *= static_cast<float>(options.downscale);
    disparity.setTo(kInvalidDisparity, ~valid);
    cv::Mat full;
    cv::resize(disparity, full, image.size(), 0, 0, cv::INTER_NEAREST);
    disparity = full;
  }
  if (!partner_is_right) cv::flip(disparity, disparity, 1);
  return disparity;
}

}  // namespace roadcalib
