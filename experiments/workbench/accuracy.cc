// Accuracy: the default calibration (every stage as `roadcalib calibrate` runs it) from seeded
// initial offsets within 0.3 m and 3 degrees per axis, its errors against the reference per run
// and per axis, and the verdict against the target the tool aims at: every run within 2 cm and
// 0.1 degree, the median within 1 cm and 0.05 degree (the paper reports about 2 cm and 0.086
// degree on real data).
#include <fmt/core.h>

#include <algorithm>

#include "experiments/workbench/experiments.h"
#include "experiments/workbench/run_table.h"
#include "render/common/elapsed.h"

namespace roadcalib::experiments {
namespace {

struct AccuracyTarget {
  double every_m = 0.02;
  double every_rad = 0.1 * kDegToRad;
  double median_m = 0.01;
  double median_rad = 0.05 * kDegToRad;
};

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

ExperimentOutput RunAccuracy(const ExperimentInput& input) {
  const auto start = SteadyClock::now();
  const int runs = input.size == ExperimentSize::kQuick ? 2 : 20;
  const CalibrationOptions options = BaseOptions(input);
  const CalibrationProblem problem(*input.drive, options, input.progress);
  RequireUsable(problem, *input.drive, "accuracy");
  const Reference reference = FindReference(*input.drive, problem, options, input.progress);
  const std::vector<Vector6d> offsets = UniformOffsets(runs, 0.3, 3.0 * kDegToRad, 1);

  RunGroup group{"default", {}};
  for (int i = 0; i < runs; ++i) {
    RunRecord run = CalibrateFromOffset(problem, reference, offsets[static_cast<std::size_t>(i)],
                                        options);
    run.seed = static_cast<std::uint64_t>(i + 1);
    ReportRun(input.progress, "accuracy", i + 1, runs, run);
    group.runs.push_back(run);
  }
  std::vector<double> translation, rotation;
  for (const RunRecord& run : group.runs) {
    translation.push_back(run.error.translation_m);
    rotation.push_back(run.error.rotation_rad);
  }
  const AccuracyTarget target;
  const double worst_m = *std::max_element(translation.begin(), translation.end());
  const double worst_rad = *std::max_element(rotation.begin(), rotation.end());
  const double median_m = Median(translation);
  const double median_rad = Median(rotation);
  const bool met = worst_m <= target.every_m && worst_rad <= target.every_rad &&
                   median_m <= target.median_m && median_rad <= target.median_rad;

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  output.csv = {input.out / "accuracy_runs.csv", input.out / "accuracy_summary.csv"};
  RunsCsv({group}).Write(output.csv[0]);
  CsvTable summary({"runs", "worst_translation_m", "worst_rotation_deg", "median_translation_m",
                    "median_rotation_deg", "target_met"});
  summary.AddRow({std::to_string(runs), Number(worst_m), Number(worst_rad * kRadToDeg),
                  Number(median_m), Number(median_rad * kRadToDeg), met ? "yes" : "no"});
  summary.Write(output.csv[1]);
  output.png = WriteErrorBoxPlots({group}, "calibration", "Accuracy", input.out, "accuracy");

  ExperimentPage page(
      "Accuracy of the default calibration",
      fmt::format("Drive {}: {} calibrations with the default options from seeded initial "
                  "offsets within 0.3 m and 3 deg per axis; errors against {}. Size: {}.",
                  input.drive->name, runs, reference.source, ToString(input.size)));
  NoteTunedOptions(input, &page);
  page.Section("Verdict");
  page.Paragraph(fmt::format(
      "Target: every run within {:g} m and {:g} deg, the median within {:g} m and {:g} deg. "
      "Measured: worst {:.4f} m and {:.3f} deg, median {:.4f} m and {:.3f} deg: the target is {}.",
      target.every_m, target.every_rad * kRadToDeg, target.median_m,
      target.median_rad * kRadToDeg, worst_m, worst_rad * kRadToDeg, median_m,
      median_rad * kRadToDeg, met ? "met" : "NOT met"));
  page.Figure(output.png[0].filename().string(), "Translation errors");
  page.Figure(output.png[1].filename().string(), "Rotation errors");
  std::vector<std::vector<std::string>> rows;
  for (const RunRecord& run : group.runs) {
    std::vector<std::string> row = {std::to_string(run.seed), ToString(run.status),
                                    Fixed(run.error.translation_m * 100.0, 2),
                                    Fixed(run.error.rotation_rad * kRadToDeg, 3)};
    for (int axis = 0; axis < 6; ++axis) {
      const double scale = axis < 3 ? 100.0 : kRadToDeg;
      row.push_back(Fixed(run.error.per_axis[axis] * scale, axis < 3 ? 2 : 3));
    }
    row.push_back(Fixed(run.seconds, 1));
    rows.push_back(std::move(row));
  }
  page.Section("Runs");
  page.Table({"seed", "status", "error cm", "error deg", "x cm", "y cm", "z cm", "roll deg",
              "pitch deg", "yaw deg", "time s"},
             rows);
  page.DataFiles(output.csv);
  output.html = input.out / "accuracy.html";
  page.Write(output.html);

  output.summary.push_back(fmt::format(
      "{} runs: worst {:.2f} cm {:.3f} deg, median {:.2f} cm {:.3f} deg; target {}", runs,
      worst_m * 100.0, worst_rad * kRadToDeg, median_m * 100.0, median_rad * kRadToDeg,
      met ? "met" : "not met"));
  output.seconds =
      SecondsSince(start);
  return output;
}

}  // namespace roadcalib::experiments
