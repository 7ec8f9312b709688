// The road from the disparity (the paper's section IV-A-1): the v-disparity image, the road
// profile pi fitted to it by RANSAC, the road mask (pixels whose disparity is close to pi at
// their row) and the horizon row, where pi meets zero disparity.
//
// For a planar road seen by a rectified pair, disparity grows linearly with the row below the
// horizon: d(v) = slope * (v - v_horizon), slope = baseline / (camera height) for a level camera
// (KITTI: 0.54 / 1.65 = 0.33), so pi is a straight line in the (v, d) plane.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>

namespace roadcalib {

struct RoadProfileOptions {
  int max_disparity = 160;  // columns of the v-disparity image, pixels (larger values clipped)
  // A v-disparity cell takes part in the fit when it counts at least this many pixels.
  int min_cell_count = 3;
  // Allowed slope of pi, disparity pixels per image row (a road, not a wall or the sky).
  double min_slope = 0.05;
  double max_slope = 2.0;
  int ransac_iterations = 400;
  double inlier_tolerance_px = 1.5;  // disparity distance of a supporting cell from pi
  // Road mask: |d - pi(v)| <= max(mask_tolerance_px, mask_relative_tolerance * pi(v)).
  // 0.06 stays below the 9 % disparity step of a 15 cm curb seen from 1.6 m.
  double mask_tolerance_px = 1.0;
  double mask_relative_tolerance = 0.06;
  int mask_close_px = 7;   // morphological closing of the mask (fills matching holes), pixels
  // Holes in the mask that the road surrounds (they touch no image border but the bottom) and
  // that cover at most this fraction of the image become road: where the stereo matcher finds
  // no disparity on smooth asphalt the road is still there, and with it the markings through
  // it. Obstacles on the road (a car ahead) reach above the road and are not surrounded; a hole
  // larger than this (a junction's island) stays out. 0: off.
  double mask_fill_holes_fraction = 0.0;
  double min_road_fraction = 0.02;  // of the image: less means "no road found"
  std::uint64_t seed = 1;           // RANSAC sampling (deterministic)

  bool Check() const;
};

// pi: d(v) = slope * v + intercept, in the full-resolution pixels of the calibrated camera.
struct RoadProfile {
  bool found = false;
  double slope = 0.0;      // disparity pixels per row
  double intercept = 0.0;  // disparity pixels at v = 0
  double horizon_v = 0.0;  // row where d = 0: -intercept / slope (the paper's L_horizon)
  double support = 0.0;    // pixels of the disparity map within tolerance of pi
  std::string message;     // why no profile was found

  double DisparityAt(double v) const { return slope * v + intercept; }
};

// The v-disparity image: CV_32S, rows of the disparity map by max_disparity + 1 columns, each
// cell counting the pixels of that row whose rounded disparity is the column.
cv::Mat ComputeVDisparity(const cv::Mat& disparity, int max_disparity);

// Fits pi by RANSAC over the v-disparity cells (two-cell hypotheses, support counted in pixels),
// then refines it by weighted least squares on the supporting cells.
RoadProfile FitRoadProfile(const cv::Mat& v_disparity, const RoadProfileOptions& options);

// CV_8U, 255 on road: below the horizon, with valid disparity close to pi at its row, closed
// morphologically and restricted to the connected regions that reach the lowest quarter of
// the image (the road the vehicle stands on). Empty (all zero) when !profile.found.
cv::Mat ComputeRoadMask(const cv::Mat& disparity, const RoadProfile& profile,
                        const RoadProfileOptions& options);

}  // namespace roadcalib
