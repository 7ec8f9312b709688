#include "render/visibility.h"

#include <stdexcept>

namespace roadcalib {

VisibleSet FindVisiblePoints(const DiscRaycaster& raycaster, const PinholeCamera& camera,
                             const Eigen::Isometry3d& T_cam_world,
                             const VisibilityOptions& options) {
  if (!options.Check()) throw std::invalid_argument("FindVisiblePoints: invalid options");
  PinholeCamera widened = camera;
  widened.width += 2 * options.margin_px;
  widened.height += 2 * options.margin_px;
  widened.cx += options.margin_px;
  widened.cy += options.margin_px;
  RenderOptions render;
  render.scale = options.scale;
  VisibleSet visible;
  visible.points = raycaster.Render(widened, T_cam_world, render).VisiblePoints();
  visible.sampling_scale = options.scale;
  return visible;
}

}  // namespace roadcalib
