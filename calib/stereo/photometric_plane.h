// The road plane refined directly on the stereo pair's intensities (beyond the paper).
//
// A plane in front of a rectified pair induces a disparity that is affine in the pixel,
// d(u, v) = alpha (u - cx) + beta (v - cy) + gamma. The refinement finds the three coefficients
// that make the partner image, warped by d, look like the calibrated camera's image on the road
// mask (Gauss-Newton on locally normalised intensities, Huber weights). Block matchers such as
// SGBM assume a fronto-parallel patch; the road is the most slanted surface in view, and their
// disparity there comes out about a per cent too large, which puts the camera centimetres too
// low (docs/real-roads.md). The direct fit warps every pixel by its own disparity and has no such
// bias.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

#include "calib/stereo/road_plane.h"
#include "render/camera/stereo_rig.h"

namespace roadcalib {

struct PhotometricPlaneOptions {
  bool enabled = true;
  double min_depth_m = 5.0;    // nearer rows: the bonnet's reflection and the image's border
  double max_depth_m = 25.0;   // as RoadPlaneOptions::max_depth_m
  int step_px = 2;             // one pixel in step x step is used
  int window_px = 7;           // side of the window of the local normalisation (odd)
  double min_gradient = 0.1;   // |d/du| of the normalised image: textureless pixels say nothing
  double huber = 0.5;          // Huber threshold on the normalised residual
  int iterations = 20;
  int min_pixels = 2000;       // fewer textured road pixels: keep the plane as it was
  // A refinement that moves the camera's height by more than this is not trusted (the road
  // mask holds something other than the road, or the images are not a rectified pair).
  double max_height_change_m = 0.15;
  bool Check() const;
};

struct PhotometricPlaneResult {
  bool refined = false;
  RoadPlane plane;           // the refined plane (the input plane when not refined)
  int pixels = 0;            // road pixels in the last iteration
  double rms_residual = 0.0; // of the normalised intensities, before and after
  double rms_residual_before = 0.0;
  std::string message;       // why the plane was kept as it was
};

// `image` is the calibrated camera's 8-bit grey image, `partner` the other camera's; the plane
// (from FitRoadPlane) is the start. Throws std::invalid_argument for options that fail Check() or
// images and mask of the wrong size or type.
PhotometricPlaneResult RefineRoadPlanePhotometric(const cv::Mat& image, const cv::Mat& partner,
                                                  const cv::Mat& road_mask, const StereoRig& rig,
                                                  const RoadPlane& plane,
                                                  const PhotometricPlaneOptions& options);

}  // namespace roadcalib
