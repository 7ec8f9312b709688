// Renders the map by Embree ray casting of oriented discs: occlusion-correct and hole-free where
// the discs touch. The reference renderer: visibility for the splat, reference and report
// renders. About 3-4 Mrays/s on 2 cores for millions of discs (dependencies.md), so too slow
// for every cost evaluation.
#pragma once

#include <memory>

#include "render/embree/embree_device.h"
#include "render/map/point_map.h"
#include "render/rendered_view.h"

namespace roadcalib {

class DiscRaycaster : public MapRenderer {
 public:
  // Builds the BVH over the map's discs (the map must outlive the raycaster). Throws
  // std::invalid_argument for an inconsistent map and std::runtime_error for Embree failures.
  DiscRaycaster(const EmbreeDevice& device, const PointMap& map);
  ~DiscRaycaster() override;

  // One ray through each pixel centre of the scaled camera (inside the region, if any); the
  // nearest disc hit within [min_depth, max_depth] fills the pixel. Parallel over rows, the rays
  // of a row cast in packets of eight.
  RenderedView Render(const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                      const RenderOptions& options) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadcalib
