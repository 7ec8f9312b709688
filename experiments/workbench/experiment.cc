#include "experiments/workbench/experiment.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "experiments/workbench/experiments.h"

namespace roadcalib::experiments {

ExperimentSize ParseExperimentSize(const std::string& text) {
  if (text == "quick") return ExperimentSize::kQuick;
  if (text == "full") return ExperimentSize::kFull;
  throw std::invalid_argument("size '" + text + "' is not quick or full");
}

std::string ToString(ExperimentSize size) {
  return size == ExperimentSize::kQuick ? "quick" : "full";
}

std::vector<int> ParseVariantNumbers(const std::string& text) {
  // No ablation has anywhere near this many variants; the cap keeps a range such as
  // 1-2000000000 from being expanded into billions of numbers before it is checked.
  constexpr int kLargestVariantNumber = 999;
  const auto malformed = [&text]() {
    return std::invalid_argument("--variants '" + text +
                                 "' is not a list of variant numbers from 1 to " +
                                 std::to_string(kLargestVariantNumber) + " (for example 1-4,9)");
  };
  const auto number = [&](const std::string& part) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(part, &used);
    } catch (const std::logic_error&) {
      throw malformed();
    }
    if (used != part.size() || value < 1 || value > kLargestVariantNumber ||
        !std::isdigit(static_cast<unsigned char>(part[0]))) {
      throw malformed();
    }
    return value;
  };
  std::vector<int> numbers;
  std::istringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const auto dash = part.find('-');
    const int first = number(part.substr(0, dash));
    const int last = dash == std::string::npos ? first : number(part.substr(dash + 1));
    if (last < first) throw malformed();
    for (int n = first; n <= last; ++n) numbers.push_back(n);
  }
  if (numbers.empty() || text.back() == ',') throw malformed();
  std::sort(numbers.begin(), numbers.end());
  numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
  return numbers;
}

const std::vector<ExperimentInfo>& Experiments() {
  static const std::vector<ExperimentInfo> experiments = {
      {"accuracy",
       "the default calibration from 20 seeded offsets within 0.3 m / 3 deg, errors against the "
       "truth and the verdict against the accuracy target",
       false, RunAccuracy, nullptr},
      {"sensitivity",
       "cost curves around the optimum per parameter, cost and number of images, informative "
       "and random selection (Fig. 8)",
       false, RunSensitivity, nullptr},
      {"repeatability",
       "calibrations from random offsets within 0.3 m / 3 deg for 1..5 images, error box plots "
       "(Fig. 9)",
       false, RunRepeatability, RepeatabilityVariants},
      {"stereo",
       "left and right cameras calibrated independently, their difference against the baseline "
       "(Table I)",
       true, RunStereoConsistency, nullptr},
      {"stereo-depth",
       "stereo's disparity against each frame's own scan at the truth, per band of depth, on the "
       "road and beside it (a drive whose LiDAR sees what the camera sees)",
       false, RunStereoDepth, nullptr},
      {"scan-on-map",
       "the geometry cost with each image's own scan in place of stereo's points, on a map built "
       "from the rest of the sweeps (a cropped drive whose LiDAR sees what the camera sees)",
       false, RunScanOnMap, nullptr},
      {"travel",
       "the camera's direction of travel (its stereo motion) against the odometry's at the "
       "truth, per pair of images, and the pitch and yaw the travel cost alone prefers",
       false, RunTravelDirection, nullptr},
      {"ablation-costs", "each cost alone and in pairs, the paper's raw forms, the weights", false,
       RunCostAblation, CostAblationVariants},
      {"ablation-optimiser", "Nelder-Mead, Sbplx, BOBYQA, and a global DIRECT-L first stage", false,
       RunOptimiserAblation, OptimiserAblationVariants},
      {"ablation-renderer", "splat against Embree ray casting for every evaluation", false,
       RunRendererAblation, RendererAblationVariants},
      {"ablation-images", "number of images, the paper's unspaced choice, random choice", false,
       RunImagesAblation, ImagesAblationVariants},
      {"basin", "success rate against the size of the initial offset (0.1..1 m, 1..10 deg)", false,
       RunBasin, BasinVariants},
      {"verdict",
       "calibrations with their self-checks from seeded offsets, the verdict against the truth: "
       "false usables and usable accurate results, on the drive and on it broken (odometry scale, "
       "LiDAR time offset)",
       true, RunVerdict, VerdictVariants},
  };
  return experiments;
}

const ExperimentInfo* FindExperiment(const std::string& name) {
  for (const ExperimentInfo& info : Experiments()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

void CheckVariantNumbers(const std::string& experiment, const std::vector<std::string>& names,
                         const std::vector<int>& numbers) {
  const int count = static_cast<int>(names.size());
  const bool all_known =
      std::all_of(numbers.begin(), numbers.end(), [count](int n) { return n >= 1 && n <= count; });
  if (all_known) return;
  if (names.empty()) {
    throw std::invalid_argument("--variants chooses among an ablation's variants; " + experiment +
                                " has none");
  }
  std::string listed;
  for (int v = 0; v < count; ++v) {
    listed += (v == 0 ? "" : ", ") + std::to_string(v + 1) + " " + names[v];
  }
  throw std::invalid_argument("--variants: " + experiment + " has " + std::to_string(count) +
                              " variants: " + listed);
}

void CheckVariants(const ExperimentInfo& info, const ExperimentInput& input) {
  if (input.variants.empty()) return;
  CheckVariantNumbers(info.name, info.variants ? info.variants(input) : std::vector<std::string>{},
                      input.variants);
}

std::vector<std::size_t> ChosenVariants(const std::string& experiment,
                                        const std::vector<std::string>& names,
                                        const std::vector<int>& numbers) {
  CheckVariantNumbers(experiment, names, numbers);
  std::vector<std::size_t> chosen;
  for (std::size_t v = 0; v < names.size(); ++v) {
    if (numbers.empty() ||
        std::find(numbers.begin(), numbers.end(), static_cast<int>(v + 1)) != numbers.end()) {
      chosen.push_back(v);
    }
  }
  return chosen;
}

std::string VariantNumbers(const std::vector<std::size_t>& chosen) {
  std::string numbers;
  for (std::size_t v : chosen) numbers += (numbers.empty() ? "" : ", ") + std::to_string(v + 1);
  return numbers;
}

std::string ChosenVariantsNote(const std::vector<std::size_t>& chosen, std::size_t count) {
  if (chosen.size() == count) return "";
  const bool one = chosen.size() == 1;
  return " Only variant" + std::string(one ? "" : "s") + " " + VariantNumbers(chosen) + " of its " +
         std::to_string(count) + (one ? " is" : " are") + " run here (the command's --variants).";
}

}  // namespace roadcalib::experiments
