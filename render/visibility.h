// Which map points the splat draws near a pose: the discs Embree's rays hit first, one per pixel
// of a ray cast at the sampling scale, for a camera widened by a margin so that points just
// outside the image are there when the pose moves a little. Occluded discs are left out, and the
// set is about as large as the image, whatever the size of the map.
#pragma once

#include <cstdint>
#include <vector>

#include "render/disc_raycaster.h"

namespace roadcalib {

struct VisibilityOptions {
  double scale = 0.5;  // of the ray cast: match the scale the splat renders at
  int margin_px = 40;  // widening of the image on every side, full-scale pixels
  bool Check() const { return scale > 0 && scale <= 2 && margin_px >= 0; }
};

struct VisibleSet {
  std::vector<std::uint32_t> points;  // map indices, ascending, distinct
  double sampling_scale = 1.0;        // about one point per pixel at this scale
};

VisibleSet FindVisiblePoints(const DiscRaycaster& raycaster, const PinholeCamera& camera,
                             const Eigen::Isometry3d& T_cam_world,
                             const VisibilityOptions& options = {});

}  // namespace roadcalib
