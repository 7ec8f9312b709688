// One cost of the calibration, evaluated on one selected image for a candidate extrinsic. Each
// cost is a small object; a new one is added by deriving from CostTerm, without touching the
// others (calib/cost/cost_function.h sums them).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "calib/cost/cost_image.h"
#include "render/map/point_map.h"
#include "render/rendered_view.h"

namespace roadcalib {

struct CostInput {
  const CostLevelImage& image;
  const RenderedView& view;               // the road map rendered at the image's level
  // view.intensity smoothed over its valid pixels (SmoothedRenderIntensity, edge_alignment_cost.h),
  // once for every term: the edges are taken from it, and NID compares the camera with it.
  const cv::Mat& smoothed_intensity;
  const Eigen::Isometry3d& T_cam_vehicle;  // the candidate extrinsic
  const Eigen::Isometry3d& T_cam_world;    // = T_cam_vehicle * image.source->T_vehicle_world
};

class CostTerm {
 public:
  virtual ~CostTerm() = default;
  virtual std::string Name() const = 0;
  // The value, or nothing when the image and the render overlap too little to say.
  virtual std::optional<double> Evaluate(const CostInput& input) const = 0;
  // What an image without enough overlap counts as, so that the optimiser is pushed back
  // towards overlap rather than rewarded for losing it.
  virtual double WorstValue(const CostLevelImage& image) const = 0;
};

}  // namespace roadcalib
