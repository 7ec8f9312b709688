// What the experiments share: the calibration options of each size, the reference that errors
// are measured against, runs of the calibrator from seeded initial offsets, and drives cut down
// to some of their frames.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "calib/calibration_json.h"
#include "calib/calibration_problem.h"
#include "calib/calibrator.h"
#include "experiments/workbench/experiment.h"
#include "render/common/angles.h"
#include "render/sim/simulate.h"

namespace roadcalib::experiments {

// The calibrator's options for an experiment of the input's size, then its tune_options. full:
// the defaults (the tool as users run it) without the cost sweep; quick: 2 images, one coarse
// level with few evaluations, no restarts and every second frame analysed, so that a smoke test
// runs in seconds.
CalibrationOptions BaseOptions(const ExperimentInput& input);

class ExperimentPage;
// Says on the page which options tuned the calibrations (input.tune_options_source), if any.
void NoteTunedOptions(const ExperimentInput& input, ExperimentPage* page);

// The simulated drive an experiment runs on when the user gives none: the straight road through
// the crosswalk (assets/scenes/straight_crosswalk.yaml), with ground truth. quick: 6 s at half
// resolution (the smallest drive that calibrates); full: 8 s at full resolution.
sim::SimulationOptions SimulatedDriveOptions(ExperimentSize size,
                                             const std::filesystem::path& out_folder);

// Errors are measured against the ground truth where the drive has one; otherwise against the
// calibration with all the problem's images from the drive's initial guess, as the paper does
// for Fig. 9.
struct Reference {
  Eigen::Isometry3d T_cam_vehicle = Eigen::Isometry3d::Identity();
  bool is_truth = false;
  std::string source;  // for the page: "ground truth" or how the calibration ended
};
Reference FindReference(const Drive& drive, const CalibrationProblem& problem,
                        const CalibrationOptions& options, const ProgressCallback& progress);

// Throws InputError naming the drive with the problem's failure when it is not usable: an
// experiment cannot run on a drive where calibration cannot work.
void RequireUsable(const CalibrationProblem& problem, const Drive& drive, const std::string& what);

// The drive keeping only the frames with these numbers: a problem prepared on it with
// choice.count = frames.size() calibrates on exactly those images (the first K of a larger
// selection, for the experiments over the number of images).
Drive WithFrames(const Drive& drive, const std::vector<int>& frames);
// The problem on the first `count` images of `problem` (its most informative ones; the map is
// built around those images only). Throws InputError when it cannot be calibrated.
std::unique_ptr<CalibrationProblem> FirstImages(const Drive& drive,
                                                const CalibrationProblem& problem,
                                                std::size_t count,
                                                const CalibrationOptions& options,
                                                const ProgressCallback& progress);

// One calibration from the reference moved by an initial offset.
struct RunRecord {
  std::uint64_t seed = 0;
  Vector6d offset = Vector6d::Zero();  // initial offset from the reference, vehicle axes
  CalibrationResult::Status status = CalibrationResult::Status::kFailed;
  ExtrinsicError initial_error;
  ExtrinsicError error;  // of the result, against the reference
  int evaluations = 0;
  double final_cost = 0.0;
  double seconds = 0.0;
};

struct SuccessCriterion {  // a run succeeded when both errors are within these
  double translation_m = 0.05;
  double rotation_rad = 0.5 * M_PI / 180.0;
  bool Accepts(const ExtrinsicError& error) const {
    return error.translation_m <= translation_m && error.rotation_rad <= rotation_rad;
  }
};

// Calibrates `problem` from PerturbExtrinsic(reference, offset). A global first stage (NLopt's
// GN_DIRECT_L over the minimizer's bounds at the coarsest level, global_evaluations of them)
// moves the start before the calibrator's local search when global_evaluations > 0.
RunRecord CalibrateFromOffset(const CalibrationProblem& problem, const Reference& reference,
                              const Vector6d& offset, const CalibrationOptions& options,
                              int global_evaluations = 0);

// The paper's initial offsets for Fig. 9: uniform within +-translation_m and +-rotation_rad
// per axis (RandomOffset), seeds first_seed, first_seed + 1, ...
std::vector<Vector6d> UniformOffsets(int count, double translation_m, double rotation_rad,
                                     std::uint64_t first_seed);
// Offsets of exactly these sizes (the norm of the translation and of the rotation part) in
// seeded random directions: the basin of convergence is measured against the offset's size.
std::vector<Vector6d> OffsetsOfSize(int count, double translation_m, double rotation_rad,
                                    std::uint64_t first_seed);

// The scan of any LiDAR taken nearest `time_s`, if within max_offset_s of it (the scan an image
// was triggered with); null otherwise.
const ScanRecord* ScanNearTime(const Drive& drive, double time_s, double max_offset_s);

// Progress after a run: "STAGE: I/N, error 0.012 m 0.08 deg" (nothing without a callback).
void ReportRun(const ProgressCallback& progress, const std::string& stage, int done, int total,
               const RunRecord& run);

}  // namespace roadcalib::experiments
