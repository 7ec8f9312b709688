#include "calib/app/experiment_command.h"

#include <fmt/core.h>
#include <tbb/global_control.h>

#include <memory>
#include <optional>
#include <stdexcept>

#include "calib/app/cli_checks.h"
#include "calib/app/drive_options.h"
#include "calib/app/options_file.h"
#include "calib/app/terminal_progress.h"
#include "calib/io/output_folder.h"
#include "experiments/workbench/experiment.h"
#include "experiments/workbench/merge_runs.h"
#include "experiments/workbench/workbench.h"

namespace roadcalib::app {
namespace {

struct ExperimentArguments {
  std::string name;
  std::string out;
  std::string size = "quick";
  DriveArguments drive;  // folder empty: a simulated drive
  std::string config;    // YAML options on top of the size's (empty: none)
  std::string variants;  // an ablation's variant (basin's size) numbers, "1-4,9" (empty: all)
  int threads = 0;       // 0: all cores
  bool list = false;
  bool overwrite = false;
  std::vector<std::string> merge;  // experiment output folders to merge into --out
};

std::string ExperimentNames() {
  std::string names;
  for (const experiments::ExperimentInfo& info : experiments::Experiments()) {
    names += (names.empty() ? "" : ", ") + info.name;
  }
  return names;
}

// The output folder (docs/output-rule.md) an experiment or a merge writes into; `inputs` are the
// folders it reads.
OutputFolderOptions ExperimentRule(const ExperimentArguments& arguments,
                                   std::vector<std::filesystem::path> inputs) {
  OutputFolderOptions rule;
  rule.command = "experiment";
  rule.overwrite = arguments.overwrite;
  rule.inputs = std::move(inputs);
  return rule;
}

// The paths of an output written into OutputFolder::Stage(), as they are once committed.
void MoveOutputPaths(const std::filesystem::path& staging, const std::filesystem::path& dir,
                     experiments::ExperimentOutput* output) {
  const auto moved = [&](std::filesystem::path* path) {
    const std::filesystem::path relative = path->lexically_relative(staging);
    if (!relative.empty() && *relative.begin() != "..") *path = dir / relative;
  };
  moved(&output->html);
  for (auto& csv : output->csv) moved(&csv);
  for (auto& png : output->png) moved(&png);
}

void PrintOutput(const experiments::ExperimentOutput& output) {
  for (const std::string& line : output.summary) fmt::print("  {}\n", line);
  fmt::print("took           {:.1f} s\n", output.seconds);
  fmt::print("page           {}\n", output.html.string());
  for (const auto& csv : output.csv) fmt::print("data           {}\n", csv.string());
}

int MergeExperimentParts(const ExperimentArguments& arguments) {
  if (!arguments.name.empty() || !arguments.drive.folder.empty() || !arguments.config.empty() ||
      !arguments.variants.empty()) {
    throw std::invalid_argument(
        "--merge reads finished runs: it takes no experiment NAME, --drive, --config or "
        "--variants");
  }
  if (arguments.out.empty()) throw std::invalid_argument("--out DIR is required");
  std::vector<std::filesystem::path> folders(arguments.merge.begin(), arguments.merge.end());
  OutputFolder out(arguments.out, ExperimentRule(arguments, folders));
  const std::filesystem::path staging = out.Stage();
  experiments::ExperimentOutput output = experiments::MergeRuns(folders, staging, out.dir());
  out.Commit("merge", {output.html.lexically_relative(staging).generic_string()});
  MoveOutputPaths(staging, out.dir(), &output);
  fmt::print("merged         {} parts\n", folders.size());
  PrintOutput(output);
  return 0;
}

int RunExperiment(const ExperimentArguments& arguments) {
  if (!arguments.merge.empty()) return MergeExperimentParts(arguments);
  if (arguments.list) {
    for (const experiments::ExperimentInfo& info : experiments::Experiments()) {
      fmt::print("{:20} {}\n", info.name, info.description);
      if (!info.variants) continue;
      experiments::ExperimentInput full;  // the variants of the full size, numbered for --variants
      full.size = experiments::ExperimentSize::kFull;
      const std::vector<std::string> names = info.variants(full);
      for (std::size_t v = 0; v < names.size(); ++v) {
        fmt::print("{:20} {:>4}  {}\n", "", v + 1, names[v]);
      }
    }
    return 0;
  }
  const experiments::ExperimentInfo* info = experiments::FindExperiment(arguments.name);
  if (info == nullptr) {
    throw std::invalid_argument("unknown experiment '" + arguments.name +
                                "'; expected one of: " + ExperimentNames());
  }
  if (arguments.out.empty()) throw std::invalid_argument("--out DIR is required");
  const experiments::ExperimentSize size = experiments::ParseExperimentSize(arguments.size);
  experiments::ExperimentInput input;
  input.size = size;
  input.out = arguments.out;
  if (!arguments.config.empty()) {
    // Read once before any work, so that a malformed file stops the command at once.
    CalibrationOptions checked;
    ApplyOptionsFile(arguments.config, &checked);
    input.tune_options = [file = arguments.config](CalibrationOptions* options) {
      ApplyOptionsFile(file, options);
    };
    input.tune_options_source = arguments.config;
  }
  if (!arguments.variants.empty()) {
    input.variants = experiments::ParseVariantNumbers(arguments.variants);
    experiments::CheckVariants(*info, input);
  }
  std::optional<tbb::global_control> threads;
  if (arguments.threads > 0) {
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(arguments.threads));
  }
  // The output folder before any work: refused, unwritable or in use, the command stops here.
  OutputFolder out(arguments.out, ExperimentRule(arguments, {arguments.drive.folder}));
  TerminalProgress progress;

  DriveArguments drive_arguments = arguments.drive;
  if (drive_arguments.folder.empty()) {
    const sim::SimulationOptions simulation =
        experiments::SimulatedDriveOptions(size, out.dir() / "drive");
    const sim::SimulationResult simulated = sim::Simulate(simulation, progress.Callback());
    progress.Finish();
    fmt::print("simulated      {} ({} frames, {:.1f} s)\n", simulated.folder.string(),
               simulated.frames, simulated.seconds);
    drive_arguments.folder = simulated.folder.string();
    drive_arguments.format = "native";
  }
  const Drive drive = LoadDriveFromArguments(drive_arguments);
  std::optional<Drive> partner;
  if (info->needs_partner) {
    partner = LoadPartnerDrive(drive_arguments, drive);
  }

  input.drive = &drive;
  input.partner_drive = partner ? &*partner : nullptr;
  input.progress = progress.Callback();
  const std::filesystem::path staging = out.Stage();
  input.out = staging;  // staged, moved into place when the experiment is complete
  experiments::ExperimentOutput output = info->run(input);
  progress.Finish();
  // One group per experiment, so that experiments sharing a folder keep each other's files.
  out.Commit("experiment-" + info->name, {output.html.lexically_relative(staging).generic_string()});
  MoveOutputPaths(staging, out.dir(), &output);

  fmt::print("experiment     {} ({}) on {}\n", info->name, ToString(size), drive.name);
  if (!arguments.config.empty()) fmt::print("options        {}\n", arguments.config);
  PrintOutput(output);
  return 0;
}

}  // namespace

void AddExperimentCommand(CLI::App* app) {
  auto arguments = std::make_shared<ExperimentArguments>();
  CLI::App* command = app->add_subcommand(
      "experiment",
      "Run one experiment of the workbench (paper Fig. 8, Fig. 9, Table I, ablations) and write "
      "its CSV data and HTML page");
  command->add_option("NAME", arguments->name, "experiment name (--list shows them)");
  command->add_flag("--list", arguments->list, "list the experiments and exit");
  command->add_option("--merge", arguments->merge,
                      "experiment output folders (parts run with --variants) to merge into one "
                      "page in --out");
  command->add_option("--out", arguments->out, "output folder");
  command->add_flag("--overwrite", arguments->overwrite,
                    "write into an --out that holds a drive or files roadcalib did not write "
                    "(only the files it writes are replaced; never an input)");
  command->add_option("--size", arguments->size, "quick (smoke test) or full (the paper's size)")
      ->capture_default_str();
  command->add_option("--drive", arguments->drive.folder,
                      "drive folder (default: simulate one into OUT/drive)");
  command->add_option("--format", arguments->drive.format,
                      "auto | native | kitti-raw | kitti-odometry")
      ->capture_default_str();
  command->add_option("--camera", arguments->drive.camera,
                      "calibrated camera: KITTI 0-3, native 0 or 1 (its partner)")
      ->capture_default_str();
  command->add_option("--frames", arguments->drive.frames, "frame numbers A:B");
  command->add_option("--lidar-azimuth", arguments->drive.lidar_azimuth,
                      "keep LiDAR points with azimuth MIN:MAX degrees");
  command->add_option("--poses", arguments->drive.poses, "KITTI odometry: the poses file");
  AddKittiArguments(command, &arguments->drive);
  command->add_option("--config", arguments->config,
                      "YAML options on top of the size's, as for calibrate (costs, optimizer, images)");
  command->add_option(
      "--variants", arguments->variants,
      "an ablation's variants (the basin's offset sizes) to run, numbered as --list shows them: "
      "1-4,9 (default: all)");
  command->add_option("--threads", arguments->threads, "worker threads (default: all cores)")
      ->check(Count());
  command->callback([arguments]() {
    const int code = RunExperiment(*arguments);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace roadcalib::app
