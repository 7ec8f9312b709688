// Plane fitting, the paper's eq. 10: distances of the map's road points, moved into the camera by
// the candidate extrinsic, to the road plane M that stereo measured in that camera. As written
// the paper sums signed distances, which cancel (points above and below the plane, or a tilted
// map crossing it, sum to nearly zero), so the default is the mean absolute (Huber) distance;
// the paper's form stays an option. Only the road points inside the image and the depth range
// where the stereo plane was measured count.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/cost/cost_term.h"

namespace roadcalib {

struct PlaneFittingOptions {
  enum class Form { kHuber, kAbsolute, kPaperSignedSum };
  Form form = Form::kHuber;
  double huber_m = 0.05;       // quadratic below, linear above
  double min_depth_m = 3.0;    // the range of depth the stereo plane is good for
  double max_depth_m = 25.0;
  int min_points = 50;
  bool Check() const { return huber_m > 0 && max_depth_m > min_depth_m && min_points > 0; }
};

// The forms' names in options files and calibration.json: "huber", "absolute", "signed_sum".
const char* ToString(PlaneFittingOptions::Form form);
std::optional<PlaneFittingOptions::Form> PlaneFormFromString(const std::string& name);

class PlaneFittingCost : public CostTerm {
 public:
  // road_points_world: the road points of the map (they must outlive the cost).
  PlaneFittingCost(const std::vector<Eigen::Vector3f>& road_points_world,
                   PlaneFittingOptions options = {});
  std::string Name() const override { return "plane"; }
  std::optional<double> Evaluate(const CostInput& input) const override;
  double WorstValue(const CostLevelImage&) const override;

 private:
  const std::vector<Eigen::Vector3f>* road_points_world_;
  PlaneFittingOptions options_;
};

}  // namespace roadcalib
