// Normalised information distance, the paper's eq. 9:
//   f_NID = 2 - (H(I_cam) + H(I_L)) / H(I_cam, I_L)
// between the camera's grey level and the rendered LiDAR intensity over the road pixels both
// cover, from their joint histogram. 0 when one determines the other, 1 when independent; it
// needs no linear relation between the two, which is why it suits camera and LiDAR.
#pragma once

#include "calib/cost/cost_term.h"

namespace roadcalib {

struct NidOptions {
  int camera_bins = 32;  // grey levels 0..255 into this many bins
  int lidar_bins = 32;   // normalised intensity 0..1 into this many bins
  int min_pixels = 500;  // fewer overlapping road pixels: not enough overlap
  // The render compared: smoothed over its valid pixels as the edge term smooths it
  // (CostInput::smoothed_intensity; each pixel of a render is one noisy LiDAR return), or as it
  // was drawn.
  bool smoothed_render = true;
  bool Check() const { return camera_bins >= 2 && lidar_bins >= 2 && min_pixels > 0; }
};

class NidCost : public CostTerm {
 public:
  explicit NidCost(NidOptions options = {});
  std::string Name() const override { return "nid"; }
  std::optional<double> Evaluate(const CostInput& input) const override;
  double WorstValue(const CostLevelImage&) const override { return 1.0; }

 private:
  NidOptions options_;
};

// NID of two equally long samples already binned into [0, bins_a) and [0, bins_b); nothing for
// an empty sample. Exposed for tests and experiments.
std::optional<double> NormalisedInformationDistance(const std::vector<int>& a, int bins_a,
                                                     const std::vector<int>& b, int bins_b);

}  // namespace roadcalib
