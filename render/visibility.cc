#include "render/visibility.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

namespace roadcalib {

std::vector<std::uint32_t> FindVisiblePoints(const DiscRaycaster& raycaster, const PointMap& map,
                                             const PinholeCamera& camera,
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
  const RenderedView depth_view = raycaster.Render(widened, T_cam_world, render);
  const PinholeCamera scaled = widened.Scaled(options.scale);

  const Eigen::Matrix3f R = T_cam_world.rotation().cast<float>();
  const Eigen::Vector3f t = T_cam_world.translation().cast<float>();
  const float min_depth = static_cast<float>(render.min_depth_m);
  std::vector<std::uint8_t> keep(map.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, map.size(), 8192),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) {
      const Eigen::Vector3f p = R * map.points_world[i] + t;
      if (!(p.z() >= min_depth)) continue;
      const int u = static_cast<int>(std::lround(scaled.fx * p.x() / p.z() + scaled.cx));
      const int v = static_cast<int>(std::lround(scaled.fy * p.y() / p.z() + scaled.cy));
      if (u < 0 || v < 0 || u >= scaled.width || v >= scaled.height) continue;
      const float surface = depth_view.depth_m.at<float>(v, u);
      if (surface <= 0.0F) continue;  // the ray caster saw nothing there: a stray point
      if (p.z() <= surface * (1.0F + static_cast<float>(options.depth_tolerance)) +
                       static_cast<float>(options.depth_slack_m)) {
        keep[i] = 1;
      }
    }
  });
  std::vector<std::uint32_t> visible;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i]) visible.push_back(static_cast<std::uint32_t>(i));
  }
  return visible;
}

}  // namespace roadcalib
