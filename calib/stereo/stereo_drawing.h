// Diagnostic pictures of the stereo analysis, for `roadcalib select` and the report (BGR 8-bit
// images; nothing is written here).
#pragma once

#include <opencv2/core/mat.hpp>

#include "calib/stereo/stereo_analysis.h"

namespace roadcalib {

// The v-disparity image (log of the counts, disparity to the right, rows down) with pi in red
// and the horizon row in yellow. Scaled up `column_scale` times horizontally for legibility, in a
// white frame with the disparity's and the row's axes.
cv::Mat DrawVDisparity(const cv::Mat& v_disparity, const RoadProfile& profile,
                       int column_scale = 2);

// The image with the road mask tinted green and the horizon row in yellow.
cv::Mat DrawRoadMask(const cv::Mat& image, const cv::Mat& road_mask, const RoadProfile& profile);

// The image with the road segments (green: voted for p_van within rho1, blue: the others), the
// voting window R_van (white), the horizon (yellow) and p_van (red cross), and a caption with
// U_van, the voting lines and U_I.
cv::Mat DrawVanishingPoint(const cv::Mat& image, const ImageAnalysis& analysis, double rho1_deg);

// A colour-mapped disparity (invalid pixels black).
cv::Mat DrawDisparity(const cv::Mat& disparity, float max_disparity);

}  // namespace roadcalib
