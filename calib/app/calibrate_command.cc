#include "calib/app/calibrate_command.h"

#include <fmt/core.h>
#include <tbb/global_control.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "calib/app/cli_checks.h"
#include "calib/app/drive_options.h"
#include "calib/app/options_file.h"
#include "calib/app/provenance.h"
#include "calib/app/terminal_progress.h"
#include "calib/calibration_json.h"
#include "calib/io/extrinsic_file.h"
#include "calib/io/extrinsic_formats.h"
#include "calib/io/input_digest.h"
#include "calib/io/input_error.h"
#include "calib/io/output_folder.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "calib/self_checks.h"
#include "calib/verdict.h"
#include "render/common/angles.h"
#include "report/calibration_report.h"
#include "report/single_file.h"
#include "roadcalib_version.h"

namespace roadcalib::app {
namespace {

struct CalibrateArguments {
  DriveArguments drive;
  std::string out;
  std::string config;
  std::string init;
  std::string init_perturb;  // "T_M,R_DEG"
  std::uint64_t seed = 1;
  int images = 0;   // 0: the configuration's (5)
  int threads = 0;  // 0: all cores
  int starts = 0;   // 0: the configuration's (3)
  bool no_stereo_check = false;
  bool no_split_check = false;
  bool no_checks = false;
  bool no_sweep = false;
  bool no_report = false;
  bool overwrite = false;
  std::string vehicle_frame = ExtrinsicFrames{}.vehicle;
  std::string camera_frame;  // empty: the drive's camera name + "_optical_frame"
};

constexpr const char* kCalibrationName = "calibration.json";

void WriteTextFile(const std::string& text, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw InputError(file, "could not be written");
}
constexpr const char* kFailedCalibrationName = "calibration.failed.json";

// Whether FILE is a calibration.json of a run that converged (what a failed run must not replace).
// The new calibration in place with no report beside it: an earlier failure's record and an
// earlier run's report (which would describe another result) removed.
void CommitCalibrationWithoutReport(OutputFolder& out) {
  out.Commit("calibration");
  out.Forget("failed-calibration");
  out.Forget(kReportGroup);
  out.Forget(kSingleFileReportGroup);
}

bool HoldsConvergedCalibration(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return false;
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return json.is_object() && json.contains("status") && json["status"] == "converged";
}

std::string AxesText(const Vector6d& v) {
  return fmt::format("x {:+.4f} y {:+.4f} z {:+.4f} m, roll {:+.3f} pitch {:+.3f} yaw {:+.3f} deg",
                     v[0], v[1], v[2], v[3] * kRadToDeg, v[4] * kRadToDeg, v[5] * kRadToDeg);
}

void PrintConsistency(const char* label, const ConsistencyCheck& check, const char* against) {
  if (!check.run) {
    fmt::print("{}not run: {}\n", label, check.not_run);
    return;
  }
  fmt::print("{}{} {:.1f} cm and {:.3f} deg from {}{}\n", label, check.second,
             100.0 * check.mismatch_m, check.mismatch_deg, against,
             check.converged ? "" : " (" + check.message + ")");
}

void PrintSelfChecks(const SelfCheckResults& checks) {
  const RepeatabilityCheck& r = checks.repeatability;
  if (r.run) {
    fmt::print("starts         {} of {} converged, within {:.1f} cm and {:.3f} deg of the result "
               "(the lowest f_sum){}\n",
               r.converged, r.starts.size(), 100.0 * r.largest_m, r.largest_deg,
               r.not_run.empty() ? "" : "; " + r.not_run);
  } else {
    fmt::print("starts         not run: {}\n", r.not_run);
  }
  PrintConsistency("stereo check   ", checks.stereo, "where the baseline puts it");
  PrintConsistency("split check    ", checks.split, "the first half's result");
}

void PrintVerdict(const Verdict& verdict) {
  std::string failed, not_run;
  for (const VerdictCheck& check : verdict.checks) {
    if (check.state == VerdictCheck::State::kFailed) failed += (failed.empty() ? "" : ", ") + check.name;
    if (check.state == VerdictCheck::State::kNotRun) not_run += (not_run.empty() ? "" : ", ") + check.name;
  }
  std::string level = ToString(verdict.level);
  for (char& c : level) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  fmt::print("verdict        {}{}{}\n", level, failed.empty() ? "" : "; failed: " + failed,
             not_run.empty() ? "" : "; not run: " + not_run);
  if (!verdict.next_step.empty()) fmt::print("next step      {}\n", verdict.next_step);
}

int RunCalibrate(const CalibrateArguments& arguments) {
  std::optional<tbb::global_control> threads;
  if (arguments.threads > 0) {
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(arguments.threads));
  }
  CalibrationOptions options;
  if (!arguments.config.empty()) ApplyOptionsFile(arguments.config, &options);
  if (arguments.images > 0) options.selection.choice.count = arguments.images;
  options.sweep.enabled = !arguments.no_sweep;
  if (arguments.starts > 0) options.checks.starts = arguments.starts;
  if (arguments.no_stereo_check) options.checks.stereo = false;
  if (arguments.no_split_check) options.checks.split = false;
  if (arguments.no_checks) {
    options.checks.starts = 1;
    options.checks.stereo = options.checks.split = false;
  }
  double t_m = 0.0, r_deg = 0.0;
  if (!arguments.init_perturb.empty()) {
    char comma = 0;
    std::istringstream text(arguments.init_perturb);
    std::string rest;
    if (!(text >> t_m >> comma >> r_deg) || comma != ',' || (text >> rest) ||
        !(t_m >= 0 && t_m <= 10) || !(r_deg >= 0 && r_deg <= 90)) {
      throw std::invalid_argument("--init-perturb '" + arguments.init_perturb +
                                  "' is not T_M,R_DEG, two numbers within 0-10 m and 0-90 deg (for example 0.3,3)");
    }
  }
  // The output folder before any work (docs/output-rule.md): refused, unwritable or in use, the
  // command stops here; locked until it ends.
  OutputFolderOptions rule;
  rule.command = "calibrate";
  rule.overwrite = arguments.overwrite;
  rule.inputs = {arguments.drive.folder};
  OutputFolder out(arguments.out, rule);
  const Drive drive = LoadDriveFromArguments(arguments.drive);

  Eigen::Isometry3d initial = drive.initial_T_cam_vehicle;
  std::string initial_source = drive.initial_guess_source;
  if (!arguments.init.empty()) {
    initial = ReadExtrinsicFile(arguments.init);
    initial_source = "from " + arguments.init;
  }
  if (!arguments.init_perturb.empty()) {
    if (!drive.ground_truth_T_cam_vehicle) {
      throw InputError(drive.source, "--init-perturb needs a ground truth, and the drive has none");
    }
    // In radians as the experiments convert (UniformOffsets), so seed N starts where their run
    // of seed N did, to the last bit.
    const Vector6d offset = RandomOffset(t_m, r_deg * kDegToRad, arguments.seed);
    initial = PerturbExtrinsic(*drive.ground_truth_T_cam_vehicle, offset);
    initial_source = fmt::format("ground truth moved by a seeded offset (seed {}, within {} m and "
                                 "{} deg per axis): {}",
                                 arguments.seed, t_m, r_deg, AxesText(offset));
  }

  TerminalProgress progress;
  CalibrationCallbacks callbacks;
  callbacks.progress = progress.Callback();
  callbacks.evaluation = [&](const TraceEntry& entry, const CostBreakdown& costs) {
    std::string stage = "optimising, " + TraceStageName(entry.level);
    if (entry.level >= 0) stage += fmt::format(" of {}", options.schedule.size());
    progress.Callback()(Progress{stage,
                                 static_cast<std::size_t>(entry.evaluation), 0,
                                 fmt::format("f_sum {:.4f}", costs.total)});
  };
  std::optional<Drive> partner;
  if (options.checks.stereo) partner = LoadPartnerDrive(arguments.drive, drive);
  const CalibrationResult result =
      CalibrateWithChecks(drive, partner ? &*partner : nullptr, initial, options, callbacks);
  progress.Finish();

  CalibrationRecord record;
  record.drive_name = drive.name;
  record.drive_source = drive.source;
  record.format = ToString(drive.format);
  record.camera_name = drive.camera_name;
  record.initial_guess_source = initial_source;
  record.ground_truth_T_cam_vehicle = drive.ground_truth_T_cam_vehicle;
  for (const LidarSensor& lidar : drive.lidars) record.T_vehicle_lidar.emplace_back(lidar.name, lidar.T_vehicle_lidar);
  record.version = kVersion;
  record.loader = {arguments.drive.format, arguments.drive.camera, arguments.drive.frames,
                   arguments.drive.lidar_azimuth, arguments.drive.poses,
                   arguments.drive.kitti_elevation_correction_deg,
                   arguments.drive.kitti_oxts_positions};
  record.config_file = arguments.config;
  record.provenance = ThisRun();
  record.provenance.inputs = DigestDriveInputs(drive);
  record.frames.vehicle = arguments.vehicle_frame;
  record.frames.camera =
      arguments.camera_frame.empty() ? drive.camera_name + "_optical_frame" : arguments.camera_frame;
  record.options = options;
  // A run that failed or did not converge does not replace a calibration that converged: its
  // record goes to calibration.failed.json and the earlier calibration.json and report stay.
  const bool keep_earlier = !result.IsUsable() && HoldsConvergedCalibration(out.dir() / kCalibrationName);
  const std::filesystem::path file = out.dir() / (keep_earlier ? kFailedCalibrationName : kCalibrationName);
  WriteJsonFile(CalibrationToJson(result, record), out.Stage() / file.filename());
  if (!keep_earlier) {
    for (const ExtrinsicFormat& format :
         ExtrinsicFormats(result.T_cam_vehicle.inverse(), record.T_vehicle_lidar, record.frames)) {
      WriteTextFile(format.text, out.Stage() / format.file);
    }
  }
  std::optional<CalibrationReportSummary> report;
  if (keep_earlier) {
    out.Commit("failed-calibration");
  } else if (arguments.no_report) {
    CommitCalibrationWithoutReport(out);
  } else {
    // The calibration and its report replace the earlier ones in one commit: a run killed while
    // the report is drawn leaves the earlier calibration and report as they were.
    try {
      report = StageCalibrationReport(drive, result, record, {}, out, progress.Callback());
    } catch (...) {
      UnstageCalibrationReport(out);  // the calibration is kept without a report
      CommitCalibrationWithoutReport(out);
      throw;
    }
    progress.Finish();
    out.Commit("calibration", {ReportHtmlName()}, ReportGroupsByTop());
    out.Forget("failed-calibration");
    out.Forget(kSingleFileReportGroup);  // it would show the earlier report
  }

  const char* banner = result.IsUsable() ? "CONVERGED" : "NOT CONVERGED";
  if (result.status == CalibrationResult::Status::kFailed) banner = "FAILED";
  fmt::print("calibration    {}{}\n", banner, result.message.empty() ? "" : ": " + result.message);
  if (result.status != CalibrationResult::Status::kFailed) {
    std::string frames;
    for (const int f : result.frames) frames += " " + std::to_string(f);
    fmt::print("images        {}\n", frames);
    if (result.scan_registration) {
      const ScanRegistrationReport& r = *result.scan_registration;
      fmt::print("scans          {} {:.3f} deg heading{}, {:.3f} deg pitch from {} of {} scan "
                 "pairs; map spread {:.3f} -> {:.3f} m{}\n",
                 r.applied ? "registered, odometry turned by" : "registered, not applied:",
                 r.heading_deg, r.heading_applied ? "" : " (found, not applied)", r.pitch_deg,
                 r.pairs_used, r.pairs, r.spread_before_m, r.spread_after_m,
                 r.message.empty() ? "" : " (" + r.message + ")");
    }
    if (result.road_levelling) {
      const RoadLevellingReport& r = *result.road_levelling;
      fmt::print("levelling      {} {:.3f} m rms (at most {:.3f} m, {:.3f} deg) over {} scans; the "
                 "road's spread between scans {:.4f} -> {:.4f} m; the LiDAR's cone {:+.3f} deg{}\n",
                 r.applied ? "applied, odometry raised or lowered by" : "not applied, it found",
                 r.rms_height_m, r.max_height_m, r.max_tilt_deg, r.scans, r.spread_before_m,
                 r.spread_after_m, r.cone_deg, r.message.empty() ? "" : " (" + r.message + ")");
    }
    fmt::print("T_vehicle_cam  {}\n", AxesText(ToXyzRpy(result.T_cam_vehicle.inverse())));
    fmt::print("change         {}\n", AxesText(result.delta));
    fmt::print("f_sum          {:.4f} -> {:.4f} in {} evaluations ({})\n", result.initial_costs.total,
               result.final_costs.total, result.evaluations, result.termination);
    // Without cost curves nothing was measured: zeros would read as a perfect result.
    if (result.sweeps.empty()) {
      fmt::print("uncertainty    not measured (no cost curves: --no-sweep)\n");
    } else {
      fmt::print("uncertainty    {}\n", AxesText(result.uncertainty));
    }
    PrintSelfChecks(result.checks);
    if (drive.ground_truth_T_cam_vehicle) {
      const ExtrinsicError error = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, result.T_cam_vehicle);
      const ExtrinsicError before = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, initial);
      fmt::print("error          {:.4f} m, {:.4f} deg (initial {:.4f} m, {:.4f} deg)\n",
                 error.translation_m, error.rotation_rad * kRadToDeg, before.translation_m,
                 before.rotation_rad * kRadToDeg);
    }
  }
  double total = 0.0;
  for (const StageTiming& timing : result.timings) total += timing.seconds;
  fmt::print("took           {:.1f} s\nwrote          {}\n", total, file.string());
  if (keep_earlier) {
    fmt::print("kept           {} and its report: an earlier calibration that converged, not "
               "replaced by a run that did not\n",
               (out.dir() / kCalibrationName).string());
  }
  const Verdict verdict =
      report ? report->verdict : JudgeCalibration(result, VerdictOptionsFor(options));
  PrintVerdict(verdict);
  if (report) fmt::print("report         {} ({:.1f} s)\n", report->html.string(), report->seconds);
  return result.IsUsable() ? 0 : 3;
}

}  // namespace

void AddCalibrateCommand(CLI::App* app) {
  auto arguments = std::make_shared<CalibrateArguments>();
  CLI::App* command = app->add_subcommand(
      "calibrate", "Calibrate T_cam_vehicle from the road and write DIR/calibration.json");
  AddDriveArguments(command, &arguments->drive);
  command->add_option("--out", arguments->out, "output folder")->required();
  command->add_option("--config", arguments->config, "YAML options (costs, optimizer, images)");
  auto* init = command->add_option("--init", arguments->init,
                                   "initial T_cam_vehicle from a YAML/JSON file (default: the drive's)");
  command->add_option("--init-perturb", arguments->init_perturb,
                      "start from the ground truth moved by a seeded offset within T_M,R_DEG per axis")
      ->excludes(init);
  command->add_option("--vehicle-frame", arguments->vehicle_frame,
                      "the vehicle frame's name in the ready-to-paste outputs (extrinsic_*.txt)")
      ->capture_default_str();
  command->add_option("--camera-frame", arguments->camera_frame,
                      "the camera frame's name there (default: the camera's name + _optical_frame)");
  command->add_option("--seed", arguments->seed, "seed of --init-perturb")->check(Seed())->capture_default_str();
  command->add_option("--images", arguments->images, "number of images K (default 5)")
      ->check(Count());
  command->add_option("--threads", arguments->threads, "worker threads (default: all cores)")
      ->check(Count());
  command->add_option("--starts", arguments->starts,
                      "calibrations from different starts around the initial guess, the lowest "
                      "cost kept (default 3; 1: the initial guess alone)")
      ->check(Count());
  command->add_flag("--no-stereo-check", arguments->no_stereo_check,
                    "do not calibrate the stereo partner on its own (the verdict cannot be usable)");
  command->add_flag("--no-split-check", arguments->no_split_check,
                    "do not calibrate each half of the images (the verdict cannot be usable)");
  command->add_flag("--no-checks", arguments->no_checks,
                    "one calibration only: --starts 1 --no-stereo-check --no-split-check")
      ->excludes("--starts");
  command->add_flag("--no-sweep", arguments->no_sweep, "skip the cost curves and uncertainty");
  command->add_flag("--no-report", arguments->no_report, "do not write DIR/report.html");
  command->add_flag("--overwrite", arguments->overwrite,
                    "write into an --out that holds a drive or files roadcalib did not write "
                    "(only the files it writes are replaced; never the input drive)");
  command->callback([arguments]() {
    const int code = RunCalibrate(*arguments);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace roadcalib::app
