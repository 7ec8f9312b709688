#include "experiments/workbench/workbench.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <stdexcept>

#include "calib/io/input_error.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "calib/optim/minimizer.h"
#include "experiments/workbench/output.h"

namespace roadcalib::experiments {

CalibrationOptions BaseOptions(const ExperimentInput& input) {
  CalibrationOptions options;
  options.sweep.enabled = false;  // the sensitivity experiment sweeps on its own
  if (input.size == ExperimentSize::kQuick) {
    options.selection.choice.count = 2;
    options.selection.frame_step = 2;
    options.plane_first_evaluations = 30;
    options.lateral_grid_steps = 2;
    options.schedule = {{0.25, 1.0, 40}};
    options.max_restarts = 0;
  }
  if (input.tune_options) input.tune_options(&options);
  return options;
}

void NoteTunedOptions(const ExperimentInput& input, ExperimentPage* page) {
  if (input.tune_options_source.empty()) return;
  page->Paragraph("Every calibration's options were tuned by " + input.tune_options_source +
                  ", on top of the options of this size.");
}

sim::SimulationOptions SimulatedDriveOptions(ExperimentSize size,
                                             const std::filesystem::path& out_folder) {
  sim::SimulationOptions options;
  options.scene_file = std::filesystem::path(ROADCALIB_SCENES_DIR) / "straight_crosswalk.yaml";
  options.out_folder = out_folder;
  options.overwrite = true;
  if (size == ExperimentSize::kQuick) {
    options.seed = 3;
    options.duration_s = 6.0;
    options.image_scale = 0.5;
  }
  return options;
}

void RequireUsable(const CalibrationProblem& problem, const Drive& drive, const std::string& what) {
  if (!problem.usable()) {
    throw InputError(drive.source, what + ": the drive cannot be calibrated: " + problem.failure());
  }
}

Reference FindReference(const Drive& drive, const CalibrationProblem& problem,
                        const CalibrationOptions& options, const ProgressCallback& progress) {
  Reference reference;
  if (drive.ground_truth_T_cam_vehicle) {
    reference.T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
    reference.is_truth = true;
    reference.source = "the drive's ground truth";
    return reference;
  }
  ReportProgress(progress, "reference: calibrating with all images", 0, 1);
  const CalibrationResult result = Calibrate(problem, drive.initial_T_cam_vehicle, options);
  ReportProgress(progress, "reference: calibrating with all images", 1, 1);
  reference.T_cam_vehicle = result.T_cam_vehicle;
  reference.source = "the calibration with all " + std::to_string(problem.images().size()) +
                     " images from the drive's initial guess (" + ToString(result.status) +
                     (result.message.empty() ? "" : ": " + result.message) + ")";
  return reference;
}

Drive WithFrames(const Drive& drive, const std::vector<int>& frames) {
  Drive subset = drive;
  subset.frames.clear();
  for (const StereoFrame& frame : drive.frames) {
    if (std::find(frames.begin(), frames.end(), frame.frame_index) != frames.end()) {
      subset.frames.push_back(frame);
    }
  }
  if (subset.frames.size() != frames.size()) {
    throw std::invalid_argument("WithFrames: some frames are not in drive " + drive.name);
  }
  return subset;
}

std::unique_ptr<CalibrationProblem> FirstImages(const Drive& drive,
                                                const CalibrationProblem& problem,
                                                std::size_t count,
                                                const CalibrationOptions& options,
                                                const ProgressCallback& progress) {
  if (count == 0 || count > problem.frames().size()) {
    throw std::invalid_argument("FirstImages: " + std::to_string(count) + " of " +
                                std::to_string(problem.frames().size()) + " images");
  }
  const std::vector<int> frames(problem.frames().begin(), problem.frames().begin() + count);
  CalibrationOptions subset = options;
  subset.selection.choice.count = static_cast<int>(count);
  subset.selection.frame_step = 1;  // every one of the kept frames
  auto first = std::make_unique<CalibrationProblem>(WithFrames(drive, frames), subset, progress);
  RequireUsable(*first, drive, "the first " + std::to_string(count) + " images");
  return first;
}

RunRecord CalibrateFromOffset(const CalibrationProblem& problem, const Reference& reference,
                              const Vector6d& offset, const CalibrationOptions& options,
                              int global_evaluations) {
  const auto start = std::chrono::steady_clock::now();
  RunRecord record;
  record.offset = offset;
  Eigen::Isometry3d initial = PerturbExtrinsic(reference.T_cam_vehicle, offset);
  record.initial_error = ErrorAgainst(reference.T_cam_vehicle, initial);
  int global_used = 0;
  if (global_evaluations > 0) {
    // DIRECT-L divides the whole box into cells and needs no start: it looks for the basin
    // before the local search refines it.
    CalibrationObjective objective(problem, options.costs, options.schedule.front(), options);
    MinimizerOptions global = options.minimizer;
    global.algorithm = "GN_DIRECT_L";
    global.max_evaluations = global_evaluations;
    const MinimizerResult found = Minimize(
        [&](const Vector6d& x) { return objective.Evaluate(PerturbExtrinsic(initial, x)).total; },
        Vector6d::Zero(), global);
    global_used = found.evaluations;
    initial = PerturbExtrinsic(initial, found.x);
  }
  const CalibrationResult result = Calibrate(problem, initial, options);
  record.status = result.status;
  record.error = ErrorAgainst(reference.T_cam_vehicle, result.T_cam_vehicle);
  record.evaluations = result.evaluations + global_used;
  record.final_cost = result.final_costs.total;
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return record;
}

std::vector<Vector6d> UniformOffsets(int count, double translation_m, double rotation_rad,
                                     std::uint64_t first_seed) {
  std::vector<Vector6d> offsets;
  for (int i = 0; i < count; ++i) {
    offsets.push_back(RandomOffset(translation_m, rotation_rad, first_seed + i));
  }
  return offsets;
}

std::vector<Vector6d> OffsetsOfSize(int count, double translation_m, double rotation_rad,
                                    std::uint64_t first_seed) {
  std::vector<Vector6d> offsets;
  for (int i = 0; i < count; ++i) {
    Vector6d direction = RandomOffset(1.0, 1.0, first_seed + i);
    Vector6d offset;
    offset.head<3>() = direction.head<3>().normalized() * translation_m;
    // For rotations of a few degrees, the angle of the roll-pitch-yaw rotation is the norm of
    // its three angles to within a fraction of a percent.
    offset.tail<3>() = direction.tail<3>().normalized() * rotation_rad;
    offsets.push_back(offset);
  }
  return offsets;
}

void ReportRun(const ProgressCallback& progress, const std::string& stage, int done, int total,
               const RunRecord& run) {
  if (!progress) return;
  progress(Progress{stage, static_cast<std::size_t>(done), static_cast<std::size_t>(total),
                    fmt::format("error {:.3f} m {:.2f} deg", run.error.translation_m,
                                run.error.rotation_rad * kRadToDeg)});
}

const ScanRecord* ScanNearTime(const Drive& drive, double time_s, double max_offset_s) {
  const ScanRecord* nearest = nullptr;
  for (const ScanRecord& scan : drive.scans) {
    if (nearest == nullptr ||
        std::abs(scan.timestamp_s - time_s) < std::abs(nearest->timestamp_s - time_s)) {
      nearest = &scan;
    }
  }
  if (nearest == nullptr || std::abs(nearest->timestamp_s - time_s) > max_offset_s) return nullptr;
  return nearest;
}

}  // namespace roadcalib::experiments
