// A rectified stereo pair seen from the calibrated camera: both cameras share the intrinsics and
// differ by a translation along the calibrated camera's x axis.
#pragma once

#include <cmath>

#include "render/camera/pinhole_camera.h"

namespace roadcalib {

struct StereoRig {
  PinholeCamera camera;      // the calibrated camera (frame `cam`); its partner has the same model
  double partner_x_m = 0.0;  // x of the partner's centre in frame `cam`: > 0 when it is to the right

  double BaselineM() const { return std::abs(partner_x_m); }
  bool PartnerIsRight() const { return partner_x_m > 0.0; }
  // Depth (z) of a point seen with the given disparity |u_cam - u_partner|, in pixels.
  double DepthFromDisparity(double disparity_px) const {
    return camera.fx * BaselineM() / disparity_px;
  }
  double DisparityFromDepth(double depth_m) const { return camera.fx * BaselineM() / depth_m; }
};

}  // namespace roadcalib
