#include "calib/stereo/image_selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace roadcalib {

bool UtilityOptions::Check() const { return max_term > 0.0 && min_voting_lines >= 0; }

bool ChoiceOptions::Check() const {
  return count >= 1 && min_spacing_s >= 0.0 && min_spacing_m >= 0.0;
}

double ImageUtility(const std::vector<LineSegment>& segments, const VanishingPoint& vanishing,
                    const UtilityOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ImageUtility: invalid UtilityOptions");
  if (!vanishing.found) return 0.0;
  double sum = 0.0;
  for (const LineSegment& segment : segments) {
    const double angle_deg = SegmentAngleDeg(segment, vanishing.point);
    sum += angle_deg > 0.0 ? std::min(1.0 / angle_deg, options.max_term) : options.max_term;
  }
  return sum * vanishing.confidence;  // eq. 7
}

Choice ChooseImages(const std::vector<Candidate>& candidates, const ChoiceOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ChooseImages: invalid ChoiceOptions");
  Choice choice;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].usable) order.push_back(i);
  }
  if (order.empty()) {
    choice.message = "no usable image (no road or no vanishing point found in any frame)";
    return choice;
  }
  const std::size_t count = static_cast<std::size_t>(options.count);
  if (options.random) {
    std::mt19937_64 random(options.seed);
    std::shuffle(order.begin(), order.end(), random);
    order.resize(std::min(order.size(), count));
    choice.chosen = order;
  } else {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return candidates[a].utility > candidates[b].utility;
    });
    auto far_enough = [&](std::size_t i) {
      for (std::size_t j : choice.chosen) {
        const Candidate& a = candidates[i];
        const Candidate& b = candidates[j];
        if (std::abs(a.timestamp_s - b.timestamp_s) < options.min_spacing_s) return false;
        if (a.distance_m >= 0.0 && b.distance_m >= 0.0 &&
            std::abs(a.distance_m - b.distance_m) < options.min_spacing_m) {
          return false;
        }
      }
      return true;
    };
    std::vector<bool> taken(candidates.size(), false);
    for (std::size_t i : order) {
      if (choice.chosen.size() == count) break;
      if (!far_enough(i)) continue;
      choice.chosen.push_back(i);
      taken[i] = true;
    }
    for (std::size_t i : order) {  // too short a drive for K spaced images: fill by utility
      if (choice.chosen.size() == count) break;
      if (taken[i]) continue;
      choice.chosen.push_back(i);
      choice.spacing_relaxed = true;
    }
    std::stable_sort(choice.chosen.begin(), choice.chosen.end(), [&](std::size_t a, std::size_t b) {
      return candidates[a].utility > candidates[b].utility;
    });
    if (choice.spacing_relaxed) {
      choice.message = "the drive is too short for " + std::to_string(count) +
                       " images at the minimum spacing; some chosen images are closer";
    }
  }
  if (choice.chosen.size() < count) {
    choice.message = "only " + std::to_string(choice.chosen.size()) + " usable images (" +
                     std::to_string(count) + " asked for)";
  }
  return choice;
}

}  // namespace roadcalib
