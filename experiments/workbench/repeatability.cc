// Repeatability (the paper's Fig. 9): N calibrations from random initial offsets within 0.3 m
// and 3 degrees per axis, for 1 to K of the informative images (the first k of the selection,
// in utility order); box plots of the translation and rotation errors per number of images.
// Each number of images is a variant (--variants): every k starts from the same offsets, so the
// rows can run in parts and be merged (MergeRuns).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>

#include "calib/io/input_error.h"
#include "experiments/workbench/experiments.h"
#include "experiments/workbench/run_table.h"

namespace roadcalib::experiments {
namespace {

struct RepeatabilityConfig {
  int runs = 40;       // the paper: 40
  int max_images = 5;  // the paper: 1 to 5
  double offset_m = 0.3;
  double offset_rad = 3.0 * kDegToRad;
  std::uint64_t first_seed = 1;
};

RepeatabilityConfig ConfigFor(ExperimentSize size) {
  RepeatabilityConfig config;
  if (size == ExperimentSize::kQuick) {
    config.runs = 2;
    config.max_images = 2;
  }
  return config;
}

}  // namespace

std::vector<std::string> RepeatabilityVariants(const ExperimentInput& input) {
  std::vector<std::string> labels;
  for (int k = 1; k <= ConfigFor(input.size).max_images; ++k) {
    labels.push_back(fmt::format("{} image{}", k, k == 1 ? "" : "s"));
  }
  return labels;
}

ExperimentOutput RunRepeatability(const ExperimentInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const RepeatabilityConfig config = ConfigFor(input.size);
  CalibrationOptions options = BaseOptions(input);
  options.selection.choice.count = config.max_images;
  const CalibrationProblem all(*input.drive, options, input.progress);
  RequireUsable(all, *input.drive, "repeatability");
  // A drive may offer fewer informative images than the experiment's most: then the rows stop
  // there, and a row asked for by number beyond them is refused before any calibration.
  const std::size_t images = all.images().size();
  std::vector<std::size_t> chosen =
      ChosenVariants("repeatability", RepeatabilityVariants(input), input.variants);
  if (input.variants.empty()) {
    chosen.resize(std::min(chosen.size(), images));
  } else if (chosen.back() + 1 > images) {
    throw InputError(input.drive->source,
                     fmt::format("repeatability: --variants asks for {} images, the drive offers "
                                 "{} informative images",
                                 chosen.back() + 1, images));
  }
  const Reference reference = FindReference(*input.drive, all, options, input.progress);
  const std::vector<Vector6d> offsets =
      UniformOffsets(config.runs, config.offset_m, config.offset_rad, config.first_seed);

  std::vector<RunGroup> groups;
  for (std::size_t v : chosen) {
    const std::size_t k = v + 1;
    const std::unique_ptr<CalibrationProblem> subset =
        k == images ? nullptr : FirstImages(*input.drive, all, k, options, input.progress);
    const CalibrationProblem& problem = subset ? *subset : all;
    RunGroup group{std::to_string(k), {}};
    const std::string stage = fmt::format("repeatability, {} of {} images", k, images);
    for (int i = 0; i < config.runs; ++i) {
      RunRecord run = CalibrateFromOffset(problem, reference, offsets[i], options);
      run.seed = config.first_seed + static_cast<std::uint64_t>(i);
      ReportRun(input.progress, stage, i + 1, config.runs, run);
      group.runs.push_back(run);
    }
    groups.push_back(std::move(group));
  }

  ExperimentOutput output;
  const SuccessCriterion success;
  output.csv = WriteRunCsvs(groups, success, input.out, "repeatability");
  output.png = WriteErrorBoxPlots(groups, GroupAxisName("repeatability"), "Repeatability",
                                  input.out, "repeatability");

  // The numbers of images this page holds (variant v is v images): "1 to 5" for the whole
  // experiment, else its part's.
  const bool from_one = chosen.size() > 1 && chosen.back() + 1 == chosen.size();
  const std::string counts =
      from_one ? fmt::format("1 to {}", chosen.size()) : VariantNumbers(chosen);
  ExperimentPage page(
      "Repeatability against the number of images (Fig. 9)",
      fmt::format("Drive {}: {} calibrations from random initial offsets within {:g} m and "
                  "{:g} deg per axis, for k = {} of the {} informative images (the first k"
                  " of the selection, in utility order). Errors are measured against {}. The "
                  "box spans the 25th to 75th percentile, the red line is the median. Size: {}.{}",
                  input.drive->name, config.runs, config.offset_m, config.offset_rad * kRadToDeg,
                  counts, images, reference.source, ToString(input.size),
                  input.variants.empty()
                      ? ""
                      : ChosenVariantsNote(chosen, static_cast<std::size_t>(config.max_images))));
  NoteTunedOptions(input, &page);
  AddRunSections(groups, success, output.png, GroupAxisName("repeatability"), output.csv, &page);
  output.html = input.out / "repeatability.html";
  page.Write(output.html);

  for (const auto& row : SummaryRows(groups, success)) {
    output.summary.push_back(fmt::format("{} images: median error {} m, {} deg, success {}",
                                         row[0], row[3], row[7], row[2]));
  }
  output.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return output;
}

}  // namespace roadcalib::experiments
