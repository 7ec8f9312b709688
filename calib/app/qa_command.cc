#include "calib/app/qa_command.h"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>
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
  std::string compare_file;  // a second extrinsic, side by side with the first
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

// The frames a calibration.json chose ("frames"), or none for any other extrinsic file.
std::vector<int> CalibrationFrames(const std::string& file) {
  if (std::filesystem::path(file).extension() != ".json") return {};
  std::ifstream in(file);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  std::vector<int> frames;
  if (!json.is_object() || !json.contains("frames") || !json["frames"].is_array()) return frames;
  for (const nlohmann::json& f : json["frames"]) {
    if (f.is_number_integer()) frames.push_back(f.get<int>());
  }
  return frames;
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
  std::vector<QaExtrinsic> extrinsics = {{T_cam_vehicle, label}};
  if (!arguments.compare_file.empty()) {
    extrinsics.push_back({ReadExtrinsicFile(arguments.compare_file), "from " + arguments.compare_file});
  }
  // A calibration's own images unless --images asks for a spread.
  if (command.count("--images") == 0 && !arguments.extrinsic_file.empty()) {
    options.frames = CalibrationFrames(arguments.extrinsic_file);
  }
  TerminalProgress progress;
  const QaResult result = WriteQaReport(drive, extrinsics, options, out, progress.Callback());
  progress.Finish();
  fmt::print("qa: {} frames rendered under {}{}, map of {} points from {} scans\n",
             result.frames.size(), extrinsics.size() > 1 ? "A (" + label + ")" : label,
             extrinsics.size() > 1 ? " and B (" + extrinsics[1].label + ")" : std::string(),
             result.map_points, result.scans_used);
  for (const QaFrame& frame : result.frames) {
    std::string line = fmt::format("qa: frame {}:", frame.frame_index);
    for (std::size_t e = 0; e < frame.views.size(); ++e) {
      const PaintDistance& a = frame.views[e].alignment;
      line += fmt::format("{} {} pixels covered, alignment {}", e == 0 ? "" : ";",
                          frame.views[e].rendered_pixels,
                          a.Measured() ? fmt::format("{:.1f} px", a.median_px) : std::string("not measured"));
    }
    if (!frame.covered) line += " - WARNING: the map covers almost nothing of this frame";
    fmt::print("{}\n", line);
  }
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
  command->add_option("--compare", arguments->compare_file,
                      "a second extrinsic file, shown beside the first and in turn with it");
  extrinsic->excludes(truth)->excludes(initial);
  truth->excludes(initial);
  command->add_option("--out", arguments->out, "output folder (index.html and PNG overlays)")->required();
  command->add_flag("--overwrite", arguments->overwrite,
                    "write into an --out that holds a drive or files roadcalib did not write "
                    "(only the files it writes are replaced; never the input drive)");
  command->add_option("--images", arguments->options.max_images,
                      "frames to render, spread evenly (default: a calibration.json's own images)")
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
