// The experiments, one function each (experiment.h lists them by name for the command).
#pragma once

#include "experiments/workbench/experiment.h"

namespace roadcalib::experiments {

ExperimentOutput RunAccuracy(const ExperimentInput& input);            // the target of issue 6
ExperimentOutput RunSensitivity(const ExperimentInput& input);         // Fig. 8
ExperimentOutput RunRepeatability(const ExperimentInput& input);       // Fig. 9
ExperimentOutput RunStereoConsistency(const ExperimentInput& input);   // Table I
ExperimentOutput RunStereoDepth(const ExperimentInput& input);         // stereo against the LiDAR
ExperimentOutput RunScanOnMap(const ExperimentInput& input);           // the map against the scan
ExperimentOutput RunTravelDirection(const ExperimentInput& input);     // stereo motion, odometry
ExperimentOutput RunCostAblation(const ExperimentInput& input);        // costs, forms, weights
ExperimentOutput RunOptimiserAblation(const ExperimentInput& input);   // NLopt algorithms
ExperimentOutput RunRendererAblation(const ExperimentInput& input);    // splat or ray cast
ExperimentOutput RunImagesAblation(const ExperimentInput& input);      // number, spacing, choice
ExperimentOutput RunBasin(const ExperimentInput& input);               // success vs offset size
ExperimentOutput RunVerdict(const ExperimentInput& input);             // the verdict against the truth

// The ablations' variants, repeatability's numbers of images and the basin's offset sizes, in
// the order they run (ExperimentInput::variants numbers them from 1).
std::vector<std::string> RepeatabilityVariants(const ExperimentInput& input);
std::vector<std::string> CostAblationVariants(const ExperimentInput& input);
std::vector<std::string> OptimiserAblationVariants(const ExperimentInput& input);
std::vector<std::string> RendererAblationVariants(const ExperimentInput& input);
std::vector<std::string> ImagesAblationVariants(const ExperimentInput& input);
std::vector<std::string> BasinVariants(const ExperimentInput& input);
std::vector<std::string> VerdictVariants(const ExperimentInput& input);

}  // namespace roadcalib::experiments
