#include "calib/cost/geometry_alignment_cost.h"

#include <stdexcept>

namespace roadcalib {

GeometryAlignmentCost::GeometryAlignmentCost(const DiscIndex& map,
                                             GeometryAlignmentOptions options)
    : map_(&map), options_(options) {
  if (!options_.Check()) throw std::invalid_argument("GeometryAlignmentCost: invalid options");
}

std::optional<double> GeometryAlignmentCost::Evaluate(const CostInput& input) const {
  const std::vector<Eigen::Vector3f>& points = input.image.source->stereo_points_cam;
  if (points.empty()) return std::nullopt;
  const Eigen::Isometry3f T_world_cam = input.T_cam_world.inverse().cast<float>();
  const double tau = options_.truncation_m;
  double sum = 0.0;
  for (const Eigen::Vector3f& p_cam : points) {
    const double d = map_->NearestDistance(T_world_cam * p_cam, tau);
    sum += d * d;
  }
  return sum / (tau * tau * static_cast<double>(points.size()));
}

double GeometryAlignmentCost::WorstValue(const CostLevelImage& /*image*/) const { return 1.0; }

}  // namespace roadcalib
