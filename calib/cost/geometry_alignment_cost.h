// Geometry alignment, beyond the paper: the scene as the stereo pair triangulates it (the road,
// kerbs, verges, posts, fences, trunks, parked cars: TriangulateStereoPoints) should lie on the
// LiDAR map's surface. Each image's points are moved into the world by the candidate extrinsic
// and the odometry, and
//   f_geometry = mean over the points of min(d, tau)^2 / tau^2,
// d the distance to the map's nearest disc (DiscIndex), tau the truncation: 0 when every point
// lies on the map, 1 when none is within tau of it (what the map lacks, the cars ahead, the trees
// beyond its window, costs the same at every pose).
//
// Why: on real roads the image terms constrain the lateral offset and the heading only through
// paint, which a LiDAR sees weakly on worn roads (KITTI drive 0013) while the camera's Canny
// edges there are the asphalt's grain and the shadows' borders; the road plane fixes height,
// pitch and roll only. What stands beside the road fixes the rest, and stereo sees its shape
// whatever the light and the paint (docs/real-roads.md).
#pragma once

#include <optional>
#include <string>

#include "calib/cost/cost_term.h"
#include "calib/map/disc_index.h"
#include "calib/stereo/stereo_points.h"

namespace roadcalib {

struct GeometryAlignmentOptions {
  double truncation_m = 0.15;  // tau: stereo's depth noise at 15 m, about
  StereoPointOptions points;   // the camera's side, per image
  DiscIndexOptions map;        // the LiDAR's side
  bool Check() const { return truncation_m > 0 && points.Check() && map.Check(); }
};

class GeometryAlignmentCost : public CostTerm {
 public:
  // map must outlive the cost.
  GeometryAlignmentCost(const DiscIndex& map, GeometryAlignmentOptions options);
  std::string Name() const override { return "geometry"; }
  std::optional<double> Evaluate(const CostInput& input) const override;
  double WorstValue(const CostLevelImage& image) const override;

 private:
  const DiscIndex* map_;
  GeometryAlignmentOptions options_;
};

}  // namespace roadcalib
