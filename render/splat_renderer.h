// Renders the map by z-buffered projection of its discs: each disc becomes the ellipse it
// projects to (linearised at its centre), so the footprint grows with 1/depth and shrinks with
// the viewing angle as the ray caster's does; optionally a pixel's intensity is blended from the
// overlapping discs of the surface it sees. Fast enough for the optimiser's inner loop; the
// DiscRaycaster is its reference, and provides the visible set it draws.
#pragma once

#include <cstdint>
#include <vector>

#include "render/map/point_map.h"
#include "render/rendered_view.h"
#include "render/visibility.h"

namespace roadcalib {

struct SplatOptions {
  double max_half_extent_px = 12.0;  // footprints are clipped to this half size (full scale)
  double blur_px = 0.25;             // every footprint covers at least this radius (no gaps on
                                     // discs seen edge-on); more makes near discs bleed into
                                     // the pixels of far ones, less leaves holes
  // With a visible set of about one point per pixel at its sampling scale, the points lie
  // render_scale / sampling_scale output pixels apart; footprints then grow to this fraction of
  // that spacing (> 1/sqrt 2 closes the gaps between the discs the set left out).
  double gap_fill = 0.75;
  // Where discs of one surface overlap, a pixel goes to the disc whose centre is nearest to the
  // surface point it sees (nearest-neighbour interpolation on the surface): the depth test adds
  // this times the squared distance, in metres, from the ray's hit to the disc's centre (3 mm at
  // 8 cm). Without it, coplanar discs (a road whose range noise the map removed) tie, and float
  // rounding picks the winner: pixels flip between discs as the pose moves by a micrometre and
  // the costs jitter. Measured in metres on the surface, not in pixels, so that near discs, whose
  // footprints are larger, do not win more than their share.
  double centre_preference_per_m = 0.5;
  // Blending: a pixel's intensity is the weighted mean of every disc of the winner's surface
  // that covers it (weight (1 - q)^2, q the pixel's place in the footprint, 0 at the centre and 1
  // at the rim), not the winning disc's alone. Nearest-centre pixels jump from one disc's return
  // to the next as the pose moves, so the image costs are steps in the pose: on the simulated
  // drive f_sum along x has bumps of 0.01-0.03 a few millimetres apart; blended, its curve is
  // smooth. Off by default: on three simulated drives it lowered the translation error on two and
  // raised the rotation error on two, and started at the truth of the test suite's short drive its
  // search ends where the cost is higher (README, "Blended intensities"). A disc belongs to the
  // winner's surface where its plane meets the pixel's ray within this distance of the winner's.
  bool blend = false;
  double blend_surface_tolerance_m = 0.05;
  bool Check() const {
    return max_half_extent_px > 0.0 && blur_px >= 0.0 && gap_fill >= 0.0 &&
           centre_preference_per_m >= 0.0 && blend_surface_tolerance_m > 0.0;
  }
};

class SplatRenderer : public MapRenderer {
 public:
  // The map must outlive the renderer. It draws every point until SetVisiblePoints is called.
  explicit SplatRenderer(const PointMap& map, SplatOptions options = {});
  // Draws only `visible` from the start: no work for the whole map, whose every disc's axes the
  // first constructor finds (a million on the default drive).
  SplatRenderer(const PointMap& map, SplatOptions options, VisibleSet visible);

  // Draws only these map points from now on (FindVisiblePoints near the current pose); refresh
  // when the pose has moved far.
  void SetVisiblePoints(VisibleSet visible);
  std::size_t VisibleCount() const { return drawn_.size(); }

  // Projects the points in parallel; pixel ties go to the nearer disc, then the lower index, so
  // the result does not depend on the thread schedule.
  RenderedView Render(const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                      const RenderOptions& options) const override;

 private:
  // Sets the drawn points and their disc axes r*a, r*b (world frame), computed once here so that
  // a render only rotates them.
  void SetDrawn(std::vector<std::uint32_t> indices);

  const PointMap* map_;
  SplatOptions options_;
  double sampling_scale_ = 0.0;  // 0: every map point is drawn, no gap filling
  std::vector<std::uint32_t> drawn_;
  std::vector<Eigen::Vector3f> axis_a_;
  std::vector<Eigen::Vector3f> axis_b_;
};

}  // namespace roadcalib
