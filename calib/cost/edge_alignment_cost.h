// Edge alignment, the paper's eq. 8: f_edge = sum_p E_L(p) G_{S_L}(p), LiDAR edges E_L (Canny on
// the rendered intensity) weighted by the distance transform G of the camera's edges on the
// road. The raw sum falls whenever fewer LiDAR edges are in view (a render that slides off the
// road scores well), so the default divides it by the number of LiDAR edge pixels: the mean
// distance, in level pixels, from a LiDAR edge to the nearest camera edge.
#pragma once

#include "calib/cost/cost_term.h"

namespace roadcalib {

struct EdgeAlignmentOptions {
  bool normalise = true;    // false: the paper's raw sum
  int min_edge_pixels = 20; // fewer LiDAR edge pixels: not enough overlap
  int border_px = 2;        // LiDAR edges this close to the render's empty pixels are ignored
  // Each pixel of a render shows one disc, whose intensity is one noisy LiDAR return: the render
  // is smoothed (a Gaussian over the valid pixels only, sigma in level pixels) before Canny.
  double lidar_smoothing_px = 0.7;
  // Canny thresholds on the smoothed render scaled to 8 bits (normalised intensity 1 = 255):
  // retro-reflective paint stands 0.5 or more above asphalt, whose own return noise must not
  // count as edges.
  double lidar_canny_low = 40.0;
  double lidar_canny_high = 100.0;
  bool Check() const {
    return min_edge_pixels > 0 && border_px >= 0 && lidar_smoothing_px >= 0 &&
           lidar_canny_high >= lidar_canny_low;
  }
};

class EdgeAlignmentCost : public CostTerm {
 public:
  explicit EdgeAlignmentCost(EdgeAlignmentOptions options = {});
  std::string Name() const override { return "edge"; }
  std::optional<double> Evaluate(const CostInput& input) const override;
  double WorstValue(const CostLevelImage& image) const override;

 private:
  EdgeAlignmentOptions options_;
};

// E_L of a rendered view: Canny on its smoothed 8-bit intensity, kept inside the road mask and
// away from the render's empty pixels. For the report too.
cv::Mat LidarEdges(const RenderedView& view, const CostLevelImage& image,
                   const EdgeAlignmentOptions& options);

}  // namespace roadcalib
