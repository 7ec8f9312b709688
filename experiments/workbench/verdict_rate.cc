// The verdict against the truth (issue 34's measure): calibrations with their self-checks, each
// from the truth moved by a seeded offset, and what the verdict, which never reads the truth,
// said of each. A false usable is a result more than 5 cm or 0.3 deg off that says usable; the
// verdict should also call most results within 2 cm and 0.1 deg usable. The variants are the
// drive as it was recorded and the drive built to fail: its odometry 3 % too long (a wrong wheel
// scale), its LiDAR's time stamps 30 ms late (an unsynchronised clock).
#include <fmt/core.h>

#include <algorithm>
#include <functional>
#include <optional>

#include "calib/calibration_json.h"
#include "calib/io/input_error.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "calib/self_checks.h"
#include "calib/verdict.h"
#include "experiments/workbench/experiments.h"
#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"
#include "render/common/elapsed.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

constexpr double kAccurateM = 0.02, kAccurateDeg = 0.1;  // a usable result should be this close
constexpr double kOffM = 0.05, kOffDeg = 0.3;            // ... and never this far off

struct BrokenDrive {
  std::string name;
  std::function<Drive(const Drive&)> make;
};

// The trajectory's positions stretched by `scale` about its first pose.
Drive OdometryScaled(const Drive& drive, double scale) {
  std::vector<Eigen::Isometry3d> poses = drive.trajectory.poses();
  if (poses.empty()) return drive;
  const Eigen::Vector3d origin = poses.front().translation();
  for (Eigen::Isometry3d& pose : poses) {
    pose.translation() = origin + scale * (pose.translation() - origin);
  }
  Drive scaled = drive;
  scaled.trajectory = drive.trajectory.WithPoses(std::move(poses));
  return scaled;
}

// Every scan stamped `late_s` after it was taken.
Drive LidarLate(const Drive& drive, double late_s) {
  Drive late = drive;
  for (ScanRecord& scan : late.scans) scan.timestamp_s += late_s;
  return late;
}

const std::vector<BrokenDrive>& Variants() {
  static const std::vector<BrokenDrive> variants = {
      {"as recorded", [](const Drive& d) { return d; }},
      {"odometry 3 % long", [](const Drive& d) { return OdometryScaled(d, 1.03); }},
      {"LiDAR 30 ms late", [](const Drive& d) { return LidarLate(d, 0.03); }},
  };
  return variants;
}

int RunsFor(ExperimentSize size) { return size == ExperimentSize::kQuick ? 1 : 20; }

// The options of a quick run (BaseOptions' one level) with enough images to split in two and the
// cost curves that the verdict's checks read; the full size's are the calibration's defaults.
CalibrationOptions CheckedOptions(const ExperimentInput& input) {
  CalibrationOptions options = BaseOptions(input);
  options.sweep.enabled = true;
  if (input.size == ExperimentSize::kQuick) {
    options.selection.choice.count = 4;
    options.sweep.steps_per_side = 2;
    options.along_road_probe = false;
    options.along_road_fit = false;
    options.checks.starts = 2;
  }
  return options;
}

std::string StatesOf(const Verdict& verdict, VerdictCheck::State state) {
  std::string names;
  for (const VerdictCheck& check : verdict.checks) {
    if (check.state == state) names += (names.empty() ? "" : " ") + check.name;
  }
  return names;
}

// Every run's error, one colour per verdict: a usable dot right of the dashed line or above 0.3
// deg is a false usable.
void WriteErrorScatter(const std::vector<std::pair<Vector6d, Verdict::Level>>& runs,
                       const std::filesystem::path& png) {
  plots::LinePlot plot;
  plot.title = "Error against the truth, by verdict";
  plot.x_label = "translation error [cm]";
  plot.y_label = "rotation error [deg]";
  const std::vector<std::pair<Verdict::Level, Eigen::Vector3d>> levels = {
      {Verdict::Level::kUsable, {0.11, 0.5, 0.23}},
      {Verdict::Level::kDoubtful, {0.6, 0.36, 0.0}},
      {Verdict::Level::kFailed, {0.7, 0.15, 0.12}}};
  for (const auto& [level, colour] : levels) {
    plots::Series series;
    series.name = ToString(level);
    series.color_rgb = colour;
    series.lines = false;
    for (const auto& [error, run_level] : runs) {
      if (run_level != level) continue;
      series.x.push_back(100.0 * error[0]);
      series.y.push_back(error[1]);
    }
    if (!series.x.empty()) plot.series.push_back(std::move(series));
  }
  // From 0, past the 5 cm and 0.3 deg that a usable result must never exceed.
  double x_max = 2.0 * 100.0 * kOffM, y_max = 2.0 * kOffDeg;
  for (const auto& run : runs) {
    x_max = std::max(x_max, 1.1 * 100.0 * run.first[0]);
    y_max = std::max(y_max, 1.1 * run.first[1]);
  }
  plot.x_range = {{0.0, x_max}};
  plot.y_range = {{0.0, y_max}};
  plot.marker_x = 100.0 * kOffM;
  plot.marker_label = "5 cm";
  plots::WriteLinePlot(plot, png);
}

struct Tally {
  int runs = 0, usable = 0, off = 0, false_usable = 0, accurate = 0, accurate_usable = 0;
};

}  // namespace

std::vector<std::string> VerdictVariants(const ExperimentInput&) {
  std::vector<std::string> names;
  for (const BrokenDrive& variant : Variants()) names.push_back(variant.name);
  return names;
}

ExperimentOutput RunVerdict(const ExperimentInput& input) {
  const auto start = SteadyClock::now();
  if (!input.drive->ground_truth_T_cam_vehicle) {
    throw InputError(input.drive->source, "verdict: the drive has no ground truth to judge against");
  }
  const std::vector<std::size_t> chosen = ChosenVariants("verdict", VerdictVariants(input), input.variants);
  const CalibrationOptions options = CheckedOptions(input);
  const int runs = RunsFor(input.size);
  const std::vector<Vector6d> offsets = UniformOffsets(runs, 0.3, 3.0 * kDegToRad, 1);
  const Eigen::Isometry3d truth = *input.drive->ground_truth_T_cam_vehicle;

  CsvTable table({"variant", "seed", "translation_error_m", "rotation_error_deg", "verdict",
                  "failed_checks", "not_run_checks", "class", "seconds"});
  CsvTable summary({"variant", "runs", "usable", "off", "false_usable", "accurate",
                    "accurate_usable"});
  std::vector<std::vector<std::string>> page_rows;
  std::vector<std::pair<Vector6d, Verdict::Level>> errors;  // translation m, rotation deg
  for (const std::size_t v : chosen) {
    const BrokenDrive& variant = Variants()[v];
    const Drive drive = variant.make(*input.drive);
    const std::optional<Drive> partner =
        input.partner_drive ? std::optional<Drive>(variant.make(*input.partner_drive)) : std::nullopt;
    Tally tally;
    for (int i = 0; i < runs; ++i) {
      ReportProgress(input.progress, fmt::format("verdict, {}: run {} of {}", variant.name, i + 1, runs),
                     static_cast<std::size_t>(i), static_cast<std::size_t>(runs));
      const auto run_start = SteadyClock::now();
      const CalibrationResult result =
          CalibrateWithChecks(drive, partner ? &*partner : nullptr,
                              PerturbExtrinsic(truth, offsets[i]), options, {input.progress, {}});
      const double seconds =
          SecondsSince(run_start);
      const Verdict verdict = JudgeCalibration(result, VerdictOptionsFor(options));
      const ExtrinsicError error = ErrorAgainst(truth, result.T_cam_vehicle);
      const double deg = error.rotation_rad * kRadToDeg;
      const bool usable = verdict.level == Verdict::Level::kUsable;
      const bool off = error.translation_m > kOffM || deg > kOffDeg;
      const bool accurate = error.translation_m <= kAccurateM && deg <= kAccurateDeg;
      ++tally.runs;
      tally.usable += usable;
      tally.off += off;
      tally.false_usable += off && usable;
      tally.accurate += accurate;
      tally.accurate_usable += accurate && usable;
      Vector6d point = Vector6d::Zero();
      point[0] = error.translation_m;
      point[1] = deg;
      errors.emplace_back(point, verdict.level);
      const std::string kind = off ? "off" : (accurate ? "accurate" : "between");
      table.AddRow({variant.name, std::to_string(i + 1), Number(error.translation_m), Number(deg),
                    ToString(verdict.level), StatesOf(verdict, VerdictCheck::State::kFailed),
                    StatesOf(verdict, VerdictCheck::State::kNotRun), kind, Number(seconds)});
      page_rows.push_back({variant.name, std::to_string(i + 1), Fixed(100.0 * error.translation_m, 1),
                           Fixed(deg, 3), ToString(verdict.level),
                           StatesOf(verdict, VerdictCheck::State::kFailed), kind});
    }
    summary.AddRow({variant.name, std::to_string(tally.runs), std::to_string(tally.usable),
                    std::to_string(tally.off), std::to_string(tally.false_usable),
                    std::to_string(tally.accurate), std::to_string(tally.accurate_usable)});
  }

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  output.csv = {input.out / "verdict_runs.csv", input.out / "verdict_summary.csv"};
  table.Write(output.csv[0]);
  summary.Write(output.csv[1]);
  output.png = {input.out / "verdict_errors.png"};
  WriteErrorScatter(errors, output.png[0]);
  ExperimentPage page(
      "The verdict against the truth",
      fmt::format("Drive {}: {} calibration{} per variant with the self-checks, each from the truth "
                  "moved by a seeded offset within 0.3 m and 3 deg per axis. The verdict never reads "
                  "the truth; here it is compared with it. A false usable is a result more than "
                  "{:g} cm or {:g} deg off that says usable; accurate is within {:g} cm and {:g} deg. "
                  "The variants break the drive on purpose: its odometry 3 % too long, its LiDAR's "
                  "time stamps 30 ms late. Size: {}.{}",
                  input.drive->name, runs, runs == 1 ? "" : "s", 100.0 * kOffM, kOffDeg,
                  100.0 * kAccurateM, kAccurateDeg, ToString(input.size),
                  input.variants.empty() ? "" : ChosenVariantsNote(chosen, Variants().size())));
  NoteTunedOptions(input, &page);
  page.Section("Errors by verdict");
  page.Figure(output.png[0].filename().string(),
              "every run's translation and rotation error against the truth, coloured by its "
              "verdict; the dashed line is 5 cm");
  page.Section("Runs");
  page.Table({"variant", "seed", "error [cm]", "error [deg]", "verdict", "failed checks", "class"},
             page_rows);
  page.DataFiles(output.csv);
  output.html = input.out / "verdict.html";
  page.Write(output.html);
  for (const auto& row : ReadCsvRows(output.csv[1])) {
    if (row.front() == "variant") continue;
    output.summary.push_back(fmt::format("{}: {} runs, {} usable, {} false usable, {} of {} accurate "
                                         "usable",
                                         row[0], row[1], row[2], row[4], row[6], row[5]));
  }
  output.seconds = SecondsSince(start);
  return output;
}

}  // namespace roadcalib::experiments
