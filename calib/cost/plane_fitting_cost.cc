#include "calib/cost/plane_fitting_cost.h"

#include <cmath>
#include <stdexcept>

namespace roadcalib {

const char* ToString(PlaneFittingOptions::Form form) {
  switch (form) {
    case PlaneFittingOptions::Form::kHuber:
      return "huber";
    case PlaneFittingOptions::Form::kAbsolute:
      return "absolute";
    case PlaneFittingOptions::Form::kPaperSignedSum:
      return "signed_sum";
  }
  return "unknown";
}

std::optional<PlaneFittingOptions::Form> PlaneFormFromString(const std::string& name) {
  for (const auto form : {PlaneFittingOptions::Form::kHuber, PlaneFittingOptions::Form::kAbsolute,
                          PlaneFittingOptions::Form::kPaperSignedSum}) {
    if (name == ToString(form)) return form;
  }
  return std::nullopt;
}

PlaneFittingCost::PlaneFittingCost(const std::vector<Eigen::Vector3f>& road_points_world,
                                   PlaneFittingOptions options)
    : road_points_world_(&road_points_world), options_(options) {
  if (!options_.Check()) throw std::invalid_argument("PlaneFittingCost: invalid options");
}

std::optional<double> PlaneFittingCost::Evaluate(const CostInput& input) const {
  const auto& plane = input.image.source->plane;
  if (!plane) return std::nullopt;
  const Eigen::Matrix3f R = input.T_cam_world.rotation().cast<float>();
  const Eigen::Vector3f t = input.T_cam_world.translation().cast<float>();
  const Eigen::Vector3f n = plane->normal.cast<float>();
  const float d = static_cast<float>(plane->distance_m);
  const PinholeCamera& camera = input.image.camera;
  double sum = 0.0;
  int count = 0;
  for (const Eigen::Vector3f& p_world : *road_points_world_) {
    const Eigen::Vector3f p = R * p_world + t;
    if (p.z() < options_.min_depth_m || p.z() > options_.max_depth_m) continue;
    const double u = camera.fx * p.x() / p.z() + camera.cx;
    const double v = camera.fy * p.y() / p.z() + camera.cy;
    if (u < 0 || v < 0 || u > camera.width - 1 || v > camera.height - 1) continue;
    const double distance = n.dot(p) + d;  // eq. 10's n_x x + n_y y + n_z z + d
    switch (options_.form) {
      case PlaneFittingOptions::Form::kPaperSignedSum:
        sum += distance;
        break;
      case PlaneFittingOptions::Form::kAbsolute:
        sum += std::abs(distance);
        break;
      case PlaneFittingOptions::Form::kHuber: {
        const double a = std::abs(distance);
        const double h = options_.huber_m;
        sum += a <= h ? 0.5 * a * a / h : a - 0.5 * h;
        break;
      }
    }
    ++count;
  }
  if (count < options_.min_points) return std::nullopt;
  return options_.form == PlaneFittingOptions::Form::kPaperSignedSum ? sum : sum / count;
}

double PlaneFittingCost::WorstValue(const CostLevelImage&) const {
  // A metre off the plane on average; the paper's signed sum has no worst value.
  return options_.form == PlaneFittingOptions::Form::kPaperSignedSum ? 0.0 : 1.0;
}

}  // namespace roadcalib
