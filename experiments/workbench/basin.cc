// The basin of convergence (issue 8, item 4): the success rate of the calibration against the
// size of the initial offset, from 0.1 m and 1 deg to 1 m and 10 deg (the two grow together).
// Offsets have exactly that size in random directions; the search bounds are widened to hold
// them (the defaults, +-0.6 m and +-6 deg, would cut the larger ones off). Each size is a variant
// (--variants): the sizes start from the same directions, so the basin can run in parts and be
// merged (MergeRuns).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <utility>

#include "experiments/workbench/experiments.h"
#include "experiments/workbench/run_table.h"

namespace roadcalib::experiments {
namespace {

struct BasinConfig {
  std::vector<double> sizes = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};  // m
  double deg_per_m = 10.0;  // rotation offset per metre of translation offset
  int runs = 20;            // per size
};

BasinConfig ConfigFor(ExperimentSize size) {
  BasinConfig config;
  if (size == ExperimentSize::kQuick) {
    config.sizes = {0.1, 0.5};
    config.runs = 1;
  }
  return config;
}

std::string SizeLabel(const BasinConfig& config, double t_m) {
  return fmt::format("{:.1f} m {:.0f} deg", t_m, t_m * config.deg_per_m);
}

}  // namespace

std::vector<std::string> BasinVariants(const ExperimentInput& input) {
  const BasinConfig config = ConfigFor(input.size);
  std::vector<std::string> labels;
  for (double t_m : config.sizes) labels.push_back(SizeLabel(config, t_m));
  return labels;
}

ExperimentOutput RunBasin(const ExperimentInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const BasinConfig config = ConfigFor(input.size);
  const std::vector<std::size_t> chosen =
      ChosenVariants("basin", BasinVariants(input), input.variants);
  const CalibrationOptions base = BaseOptions(input);
  const CalibrationProblem problem(*input.drive, base, input.progress);
  RequireUsable(problem, *input.drive, "basin");
  const Reference reference = FindReference(*input.drive, problem, base, input.progress);

  std::vector<RunGroup> groups;
  std::vector<double> sizes;  // of the groups
  for (std::size_t s : chosen) {
    const double t_m = config.sizes[s];
    sizes.push_back(t_m);
    const double r_rad = t_m * config.deg_per_m * kDegToRad;
    CalibrationOptions options = base;
    for (int a = 0; a < 6; ++a) {
      const double reach = 1.5 * (a < 3 ? t_m : r_rad);
      options.minimizer.upper[a] = std::max(options.minimizer.upper[a], reach);
      options.minimizer.lower[a] = -options.minimizer.upper[a];
    }
    RunGroup group{SizeLabel(config, t_m), {}};
    const std::string stage = fmt::format("basin, offset {} of {} ({})", s + 1,
                                          config.sizes.size(), group.label);
    const std::vector<Vector6d> offsets = OffsetsOfSize(config.runs, t_m, r_rad, 1);
    for (int i = 0; i < config.runs; ++i) {
      RunRecord run = CalibrateFromOffset(problem, reference, offsets[i], options);
      run.seed = static_cast<std::uint64_t>(i + 1);
      ReportRun(input.progress, stage, i + 1, config.runs, run);
      group.runs.push_back(run);
    }
    groups.push_back(std::move(group));
  }

  ExperimentOutput output;
  const SuccessCriterion success;
  output.csv = WriteRunCsvs(groups, success, input.out, "basin");

  output.png = {WriteSuccessRatePlot(groups, sizes, success, input.out, "basin")};
  for (const auto& png :
       WriteErrorBoxPlots(groups, GroupAxisName("basin"), "Basin", input.out, "basin")) {
    output.png.push_back(png);
  }

  ExperimentPage page(
      "Basin of convergence",
      fmt::format("Drive {}: {} calibrations per offset size from offsets of exactly that size "
                  "(translation norm, and rotation angle at {:g} deg per m) in random directions; "
                  "the search bounds are widened to 1.5 times the offset where the defaults are "
                  "smaller. Errors against {}. Size: {}.{}",
                  input.drive->name, config.runs, config.deg_per_m, reference.source,
                  ToString(input.size), ChosenVariantsNote(chosen, config.sizes.size())));
  NoteTunedOptions(input, &page);
  AddSuccessRateSection(output.png[0], &page);
  AddRunSections(groups, success, {output.png[1], output.png[2]}, GroupAxisName("basin"),
                 output.csv, &page);
  output.html = input.out / "basin.html";
  page.Write(output.html);
  for (const auto& row : SummaryRows(groups, success)) {
    output.summary.push_back(fmt::format("offset {}: success {}, median error {} m, {} deg",
                                         row[0], row[2], row[3], row[7]));
  }
  output.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return output;
}

}  // namespace roadcalib::experiments
