#include "calib/app/qa_command.h"

#include <fmt/core.h>

#include <memory>
#include <stdexcept>

#include "calib/app/cli_checks.h"
#include "calib/app/drive_options.h"
#include "calib/app/options_file.h"
#include "calib/app/terminal_progress.h"
#include "calib/io/extrinsic_file.h"
#include "calib/io/input_error.h"
#include "calib/io/output_folder.h"
#include "report/qa_report.h"

namespace roadcalib::app {
namespace {

struct QaArguments {
  DriveArguments drive;
  std::string extrinsic_file;
  bool ground_truth = false;
  bool initial = false;
  std::string out;
  bool overwrite = false;
  std::string config;  // its map: block, as calibrate reads it
  QaOptions options;
};

// The map options: the --config file's `map:` block, then the map flags given on the command
// line on top of it, so that qa renders the map a calibration with that file compares with.
LocalMapOptions MapOptions(const QaArguments& arguments, const CLI::App& command) {
  if (arguments.config.empty()) return arguments.options.map;
  CalibrationOptions calibration;
  ApplyOptionsFile(arguments.config, &calibration);
  LocalMapOptions map = calibration.map;
  const LocalMapOptions& flags = arguments.options.map;
  if (command.count("--keep-moving-objects") > 0) map.free_space.enabled = flags.free_space.enabled;
  if (command.count("--window-behind") > 0) map.window_behind_m = flags.window_behind_m;
  if (command.count("--window-ahead") > 0) map.window_ahead_m = flags.window_ahead_m;
  if (command.count("--voxel") > 0) map.voxel_m = flags.voxel_m;
  return map;
}

void RunQa(const QaArguments& arguments, const CLI::App& command) {
  QaOptions options = arguments.options;
  options.map = MapOptions(arguments, command);
  // The output folder before any work (docs/output-rule.md).
  OutputFolderOptions rule;
  rule.command = "qa";
  rule.overwrite = arguments.overwrite;
  rule.inputs = {arguments.drive.folder};
  OutputFolder out(arguments.out, rule);
  const Drive drive = LoadDriveFromArguments(arguments.drive);
  Eigen::Isometry3d T_cam_vehicle;
  std::string label;
  if (!arguments.extrinsic_file.empty()) {
    T_cam_vehicle = ReadExtrinsicFile(arguments.extrinsic_file);
    label = "from " + arguments.extrinsic_file;
  } else if (arguments.initial || (!arguments.ground_truth && !drive.ground_truth_T_cam_vehicle)) {
    T_cam_vehicle = drive.initial_T_cam_vehicle;
    label = "initial guess (" + drive.initial_guess_source + ")";
  } else {
    if (!drive.ground_truth_T_cam_vehicle) {
      throw InputError(drive.source, "the drive has no ground truth (use --initial or --extrinsic)");
    }
    T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
    label = "ground truth";
  }
  TerminalProgress progress;
  const QaResult result =
      WriteQaReport(drive, T_cam_vehicle, label, options, out, progress.Callback());
  progress.Finish();
  fmt::print("qa: {} frames rendered with the {}, map of {} points from {} scans\n",
             result.frames.size(), label, result.map_points, result.scans_used);
  fmt::print("qa: {} points of moving objects removed ({} of {} voxels); {} of {} lasers' "
             "intensities normalised (gains {:.2f} to {:.2f}, 5th to 95th percentile)\n",
             result.moving_removed.points_removed, result.moving_removed.voxels_removed,
             result.moving_removed.voxels, result.laser_gain.normalised, result.laser_gain.lasers,
             result.laser_gain.gain_low, result.laser_gain.gain_high);
  fmt::print("wrote {}\n", result.index_html.string());
}

}  // namespace

void AddQaCommand(CLI::App* app) {
  auto arguments = std::make_shared<QaArguments>();
  CLI::App* command = app->add_subcommand(
      "qa", "Render the accumulated map into frames under an extrinsic and write overlays");
  AddDriveArguments(command, &arguments->drive);
  auto* extrinsic = command->add_option("--extrinsic", arguments->extrinsic_file,
                                        "YAML/JSON file with T_cam_vehicle (e.g. calibration.json)");
  auto* truth = command->add_flag("--ground-truth", arguments->ground_truth,
                                  "use the drive's ground truth (the default when it has one)");
  auto* initial = command->add_flag("--initial", arguments->initial, "use the drive's initial guess");
  extrinsic->excludes(truth)->excludes(initial);
  truth->excludes(initial);
  command->add_option("--out", arguments->out, "output folder (index.html and PNG overlays)")->required();
  command->add_flag("--overwrite", arguments->overwrite,
                    "write into an --out that holds a drive or files roadcalib did not write "
                    "(only the files it writes are replaced; never the input drive)");
  command->add_option("--images", arguments->options.max_images, "frames to render, spread evenly")
      ->capture_default_str()
      ->check(Count());
  command->add_flag("!--keep-moving-objects",
                    arguments->options.map.free_space.enabled,
                    "keep the points that other sweeps see through (by default they are removed)");
  command->add_option("--window-behind", arguments->options.map.window_behind_m,
                      "map window behind each frame, m")
      ->capture_default_str();
  command->add_option("--window-ahead", arguments->options.map.window_ahead_m,
                      "map window ahead of each frame, m")
      ->capture_default_str();
  command->add_option("--voxel", arguments->options.map.voxel_m, "voxel size for the map, m (0: off)")
      ->capture_default_str();
  command->add_option("--config", arguments->config,
                      "YAML options as for calibrate: its map: block builds the map rendered here "
                      "(the flags above override it)");
  command->callback([arguments, command]() { RunQa(*arguments, *command); });
}

}  // namespace roadcalib::app
