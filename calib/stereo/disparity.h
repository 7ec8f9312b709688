// Dense disparity of a rectified stereo pair with OpenCV's semi-global matcher (the paper's
// D(p_uv), section IV-A-1), always with the calibrated camera as the reference image.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace roadcalib {

struct DisparityOptions {
  int num_disparities = 128;  // search range at full resolution, pixels (rounded up to 16s)
  int block_size = 5;         // SGBM matching block, pixels (odd), at the matching resolution
  int p1_per_pixel = 8;       // SGBM smoothness penalties per block pixel (P1 = 8 * block^2)
  int p2_per_pixel = 32;      //   and for larger jumps (P2 = 32 * block^2)
  int uniqueness_ratio = 10;  // percent margin of the best cost over the second best
  int speckle_window = 100;   // speckle filter region, pixels (0: off)
  int speckle_range = 2;      // disparity variation inside a speckle region, pixels
  int disp12_max_diff = 1;    // left-right consistency tolerance, pixels (< 0: off)
  // Sub-sampled mode for speed: match at 1/downscale of the resolution and scale the
  // disparity back up (values times downscale, nearest-neighbour upsampling). 1: full size.
  int downscale = 1;
  bool three_way = true;  // cv::StereoSGBM::MODE_SGBM_3WAY (fast) instead of MODE_SGBM

  bool Check() const;
};

// Disparity, CV_32F of the calibrated camera's size, in full-resolution pixels
// |u_cam - u_partner| (> 0); pixels without a match hold kInvalidDisparity.
inline constexpr float kInvalidDisparity = -1.0f;

// `image` is the calibrated camera's 8-bit grey image, `partner` the other camera's, of equal
// size. When the partner is to the LEFT (the calibrated camera is the right one of the pair),
// both images are mirrored so that the calibrated camera is still the reference, then the
// disparity is mirrored back. Throws std::invalid_argument for empty, non-8-bit-grey or
// mismatched images, or options that fail Check().
cv::Mat ComputeDisparity(const cv::Mat& image, const cv::Mat& partner, bool partner_is_right,
                         const DisparityOptions& options);

}  // namespace roadcalib
