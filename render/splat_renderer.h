// Renders the map by z-buffered projection of its discs: each disc becomes the ellipse it
// projects to (linearised at its centre), so the footprint grows with 1/depth and shrinks with
// the viewing angle as the ray caster's does. Fast enough for the optimiser's inner loop; the
// DiscRaycaster is its reference, and provides the visible set it draws.
#pragma once

#include <cstdint>
#include <vector>

#include "render/map/point_map.h"
#include "render/rendered_view.h"

namespace roadcalib {

struct SplatOptions {
  double max_half_extent_px = 12.0;  // footprints are clipped to this half size (full scale)
  double blur_px = 0.25;             // every footprint covers at least this radius (no gaps on
                                     // discs seen edge-on); more makes near discs bleed into
                                     // the pixels of far ones, less leaves holes
  bool Check() const { return max_half_extent_px > 0.0 && blur_px >= 0.0; }
};

class SplatRenderer : public MapRenderer {
 public:
  // The map must outlive the renderer. It draws every point until SetVisiblePoints is called.
  explicit SplatRenderer(const PointMap& map, SplatOptions options = {});

  // Draws only these map points from now on (for example DiscRaycaster's view near the current
  // pose, RenderedView::VisiblePoints()); refresh when the pose has moved far.
  void SetVisiblePoints(std::vector<std::uint32_t> indices);
  std::size_t VisibleCount() const;

  // Projects the points in parallel; pixel ties go to the nearer disc, then the lower index, so
  // the result does not depend on the thread schedule.
  RenderedView Render(const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                      const RenderOptions& options) const override;

 private:
  const PointMap* map_;
  SplatOptions options_;
  bool all_points_ = true;
  std::vector<std::uint32_t> visible_;
};

}  // namespace roadcalib
