#include "experiments/workbench/experiment.h"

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

const std::vector<ExperimentInfo>& Experiments() {
  static const std::vector<ExperimentInfo> experiments = {
      {"accuracy",
       "the default calibration from 20 seeded offsets within 0.3 m / 3 deg, errors against the "
       "truth and the verdict against the accuracy target",
       false, RunAccuracy},
      {"sensitivity",
       "cost curves around the optimum per parameter, cost and number of images, informative "
       "and random selection (Fig. 8)",
       false, RunSensitivity},
      {"repeatability",
       "calibrations from random offsets within 0.3 m / 3 deg for 1..5 images, error box plots "
       "(Fig. 9)",
       false, RunRepeatability},
      {"stereo",
       "left and right cameras calibrated independently, their difference against the baseline "
       "(Table I)",
       true, RunStereoConsistency},
      {"ablation-costs", "each cost alone and in pairs, the paper's raw forms, the weights", false,
       RunCostAblation},
      {"ablation-optimiser", "Nelder-Mead, Sbplx, BOBYQA, and a global DIRECT-L first stage",
       false, RunOptimiserAblation},
      {"ablation-renderer", "splat against Embree ray casting for every evaluation", false,
       RunRendererAblation},
      {"ablation-images", "number of images, the paper's unspaced choice, random choice", false,
       RunImagesAblation},
      {"basin", "success rate against the size of the initial offset (0.1..1 m, 1..10 deg)",
       false, RunBasin},
  };
  return experiments;
}

const ExperimentInfo* FindExperiment(const std::string& name) {
  for (const ExperimentInfo& info : Experiments()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace roadcalib::experiments
