#include "calib/cost/nid_cost.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roadcalib {

std::optional<double> NormalisedInformationDistance(const std::vector<int>& a, int bins_a,
                                                     const std::vector<int>& b, int bins_b) {
  if (a.empty() || a.size() != b.size()) return std::nullopt;
  std::vector<double> joint(static_cast<std::size_t>(bins_a * bins_b), 0.0);
  std::vector<double> pa(static_cast<std::size_t>(bins_a), 0.0);
  std::vector<double> pb(static_cast<std::size_t>(bins_b), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    joint[static_cast<std::size_t>(a[i] * bins_b + b[i])] += 1.0;
    pa[static_cast<std::size_t>(a[i])] += 1.0;
    pb[static_cast<std::size_t>(b[i])] += 1.0;
  }
  const double n = static_cast<double>(a.size());
  const auto entropy = [n](const std::vector<double>& counts) {
    double h = 0.0;
    for (const double c : counts) {
      if (c > 0.0) h -= (c / n) * std::log(c / n);
    }
    return h;
  };
  const double h_joint = entropy(joint);
  if (h_joint <= 0.0) return 0.0;  // both constant: nothing tells them apart
  return 2.0 - (entropy(pa) + entropy(pb)) / h_joint;
}

NidCost::NidCost(NidOptions options) : options_(options) {
  if (!options_.Check()) throw std::invalid_argument("NidCost: invalid options");
}

std::optional<double> NidCost::Evaluate(const CostInput& input) const {
  const cv::Mat& rendered = options_.smoothed_render ? input.smoothed_intensity : input.view.intensity;
  std::vector<int> camera, lidar;
  camera.reserve(static_cast<std::size_t>(input.view.valid.total()));
  lidar.reserve(camera.capacity());
  for (int v = 0; v < input.view.valid.rows; ++v) {
    const std::uint8_t* valid = input.view.valid.ptr<std::uint8_t>(v);
    const std::uint8_t* road = input.image.road_mask.ptr<std::uint8_t>(v);
    const std::uint8_t* grey = input.image.grey.ptr<std::uint8_t>(v);
    const float* intensity = rendered.ptr<float>(v);
    for (int u = 0; u < input.view.valid.cols; ++u) {
      if (!valid[u] || !road[u]) continue;
      camera.push_back(grey[u] * options_.camera_bins / 256);
      lidar.push_back(std::clamp(static_cast<int>(intensity[u] * options_.lidar_bins), 0,
                                 options_.lidar_bins - 1));
    }
  }
  if (static_cast<int>(camera.size()) < options_.min_pixels) return std::nullopt;
  return NormalisedInformationDistance(camera, options_.camera_bins, lidar, options_.lidar_bins);
}

}  // namespace roadcalib
