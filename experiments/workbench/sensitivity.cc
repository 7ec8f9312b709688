// Cost sensitivity (the paper's Fig. 8): around the optimum (the ground truth, or the all-images
// calibration), each of the six parameters swept alone, every cost and f_sum evaluated, with the
// first 1, 2, 3 and 4 informative images (utility order, rows 1-4 of the figure) and with images
// chosen at random instead (its last row).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>

#include "calib/optim/extrinsic_perturbation.h"
#include "experiments/workbench/experiments.h"
#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"
#include "render/geometry/rigid_transform.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

struct SensitivityConfig {
  int max_images = 4;  // the paper: 1 to 4
  int steps_per_side = 15;
  double range_m = 0.3;  // each translation swept over +-range
  double range_rad = 3.0 * kDegToRad;
  std::uint64_t random_seed = 1;
};

SensitivityConfig ConfigFor(ExperimentSize size) {
  SensitivityConfig config;
  if (size == ExperimentSize::kQuick) {
    config.max_images = 2;
    config.steps_per_side = 2;
  }
  return config;
}

// One curve: f at the offsets of one axis, for one selection and number of images.
struct Curve {
  std::string selection;  // "informative" or "random"
  int images = 0;
  int axis = 0;
  std::vector<double> offsets;  // m or deg, for the plot and the CSV
  std::vector<std::string> names;            // of the terms, then "f_sum"
  std::vector<std::vector<double>> values;   // [name][offset]
};

// Scales a curve to [0, 1] over its sweep (all 0.5 when flat): the terms differ by orders of
// magnitude and the figure compares their shapes, as Fig. 8 does.
std::vector<double> Normalised(const std::vector<double>& values) {
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  std::vector<double> out;
  for (double v : values) out.push_back(*high > *low ? (v - *low) / (*high - *low) : 0.5);
  return out;
}

std::vector<Curve> Sweep(const CalibrationProblem& problem, const std::string& selection,
                         const Eigen::Isometry3d& optimum, const CalibrationOptions& options,
                         const SensitivityConfig& config, const ProgressCallback& progress) {
  std::vector<Curve> curves;
  const std::size_t images = problem.images().size();
  const int n = config.steps_per_side;
  for (std::size_t k = 1; k <= images; ++k) {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < k; ++i) indices.push_back(i);
    CalibrationObjective objective(problem, options.costs, options.schedule.back(), options,
                                   indices);
    for (int axis = 0; axis < 6; ++axis) {
      Curve curve{selection, static_cast<int>(k), axis, {}, {}, {}};
      const double range = axis < 3 ? config.range_m : config.range_rad;
      for (int step = -n; step <= n; ++step) {
        Vector6d delta = Vector6d::Zero();
        delta[axis] = range * step / n;
        const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(optimum, delta));
        if (curve.names.empty()) {
          for (const TermValue& term : costs.terms) curve.names.push_back(term.name);
          curve.names.push_back("f_sum");
          curve.values.resize(curve.names.size());
        }
        for (std::size_t t = 0; t < costs.terms.size(); ++t) {
          curve.values[t].push_back(costs.terms[t].value);
        }
        curve.values.back().push_back(costs.total);
        curve.offsets.push_back(axis < 3 ? delta[axis] : delta[axis] * kRadToDeg);
      }
      curves.push_back(std::move(curve));
      ReportProgress(progress, fmt::format("sensitivity, {} selection, {} of {} images", selection,
                                           k, images),
                     static_cast<std::size_t>(axis + 1), 6);
    }
  }
  return curves;
}

}  // namespace

ExperimentOutput RunSensitivity(const ExperimentInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const SensitivityConfig config = ConfigFor(input.size);
  CalibrationOptions options = BaseOptions(input);
  options.selection.choice.count = config.max_images;
  const CalibrationProblem informative(*input.drive, options, input.progress);
  RequireUsable(informative, *input.drive, "sensitivity");
  const Reference reference = FindReference(*input.drive, informative, options, input.progress);
  CalibrationOptions random_options = options;
  random_options.selection.choice.random = true;
  random_options.selection.choice.seed = config.random_seed;
  const CalibrationProblem random(*input.drive, random_options, input.progress);
  RequireUsable(random, *input.drive, "sensitivity, random selection");

  std::vector<Curve> curves =
      Sweep(informative, "informative", reference.T_cam_vehicle, options, config, input.progress);
  for (Curve& curve :
       Sweep(random, "random", reference.T_cam_vehicle, options, config, input.progress)) {
    curves.push_back(std::move(curve));
  }

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  std::vector<std::string> header = {"selection", "images", "axis", "offset", "unit"};
  for (const std::string& name : curves.front().names) header.push_back(name);
  CsvTable table(header);
  for (const Curve& curve : curves) {
    for (std::size_t i = 0; i < curve.offsets.size(); ++i) {
      std::vector<std::string> row = {curve.selection, std::to_string(curve.images),
                                      kXyzRpyNames[curve.axis], Number(curve.offsets[i]),
                                      curve.axis < 3 ? "m" : "deg"};
      for (const auto& values : curve.values) row.push_back(Number(values[i]));
      table.AddRow(std::move(row));
    }
  }
  output.csv = {input.out / "sensitivity.csv"};
  table.Write(output.csv[0]);

  ExperimentPage page(
      "Cost sensitivity around the optimum (Fig. 8)",
      fmt::format("Drive {}: each parameter moved alone by up to {:g} m or {:g} deg from {}, in {} "
                  "steps a side; every cost (unweighted) and f_sum at the finest level ({} of "
                  "the resolution). Each curve is scaled to [0, 1] over its sweep to compare "
                  "shapes; the CSV holds the raw values. Size: {}.",
                  input.drive->name, config.range_m, config.range_rad * kRadToDeg,
                  reference.source, config.steps_per_side, options.schedule.back().scale,
                  ToString(input.size)));
  NoteTunedOptions(input, &page);
  // One grid (the six parameters) per selection and number of images: the rows of Fig. 8.
  for (const std::string selection : {"informative", "random"}) {
    page.Section(selection == "informative" ? "Informative selection (utility order)"
                                            : "Random selection");
    for (int k = 1; k <= config.max_images; ++k) {
      std::vector<plots::LinePlot> grid;
      for (const Curve& curve : curves) {
        if (curve.selection != selection || curve.images != k) continue;
        plots::LinePlot plot;
        plot.title = kXyzRpyNames[curve.axis];
        plot.x_label = curve.axis < 3 ? "offset [m]" : "offset [deg]";
        plot.y_label = "cost, scaled";
        plot.legend_position = plots::LegendPosition::kTopCenter;
        plot.show_legend = curve.axis == 0;  // one legend for the grid: the curves stay visible
        plot.marker_x = 0.0;
        plot.width_px = 480;
        plot.height_px = 340;
        for (std::size_t t = 0; t < curve.names.size(); ++t) {
          plots::Series series;
          series.name = curve.names[t];
          series.x = curve.offsets;
          series.y = Normalised(curve.values[t]);
          if (curve.names[t] == "f_sum") {
            series.color_rgb = Eigen::Vector3d(0.1, 0.1, 0.1);
            series.line_width_px = 3.0;
          }
          plot.series.push_back(series);
        }
        grid.push_back(plot);
      }
      if (grid.empty()) continue;  // fewer images were usable than asked for
      const std::filesystem::path png = input.out / fmt::format("sensitivity_{}_{}.png", selection, k);
      plots::WritePlotGrid(grid, 3, png);
      output.png.push_back(png);
      page.Figure(png.filename().string(),
                  fmt::format("{} selection, {} image{}", selection, k, k > 1 ? "s" : ""));
    }
  }
  page.DataFiles(output.csv);
  output.html = input.out / "sensitivity.html";
  page.Write(output.html);
  output.summary.push_back(fmt::format("{} curves of {} points", curves.size(),
                                       2 * config.steps_per_side + 1));
  output.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return output;
}

}  // namespace roadcalib::experiments
