// Which map points the splat should draw near a pose: the points on surfaces the ray caster sees.
// A point is visible when its depth is within a tolerance of the ray-cast depth at its pixel, so
// every disc of a visible surface is kept (not one per pixel) and occluded ones are dropped; the
// camera is widened by a margin so that points just outside the image are there when the pose
// moves a little.
#pragma once

#include <cstdint>
#include <vector>

#include "render/disc_raycaster.h"

namespace roadcalib {

struct VisibilityOptions {
  double scale = 0.5;              // resolution of the depth ray cast
  int margin_px = 40;              // widening of the image on every side, full-scale pixels
  double depth_tolerance = 0.05;   // relative: kept when z <= ray-cast depth * (1 + tolerance)
  double depth_slack_m = 0.15;     // plus this, for discs seen at grazing angles
  bool Check() const { return scale > 0 && scale <= 1 && margin_px >= 0 && depth_tolerance >= 0; }
};

std::vector<std::uint32_t> FindVisiblePoints(const DiscRaycaster& raycaster, const PointMap& map,
                                             const PinholeCamera& camera,
                                             const Eigen::Isometry3d& T_cam_world,
                                             const VisibilityOptions& options = {});

}  // namespace roadcalib
