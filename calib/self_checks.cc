#include "calib/self_checks.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "calib/optim/extrinsic_perturbation.h"
#include "render/common/angles.h"
#include "render/common/elapsed.h"

namespace roadcalib {
namespace {

double StageSeconds(const CalibrationResult& result, const std::string& stage) {
  double seconds = 0.0;
  for (const StageTiming& timing : result.timings) {
    if (timing.stage == stage) seconds += timing.seconds;
  }
  return seconds;
}

double TotalSeconds(const CalibrationResult& result) {
  double seconds = 0.0;
  for (const StageTiming& timing : result.timings) seconds += timing.seconds;
  return seconds;
}

// The callbacks of a check's calibration: its progress and evaluations as progress lines whose
// stage begins with `prefix`, so that the terminal shows which check is running.
CalibrationCallbacks PrefixedCallbacks(const CalibrationCallbacks& callbacks,
                                       const std::string& prefix) {
  CalibrationCallbacks prefixed;
  if (!callbacks.progress) return prefixed;
  const ProgressCallback progress = callbacks.progress;
  prefixed.progress = [progress, prefix](const Progress& p) {
    progress(Progress{prefix + p.stage, p.done, p.total, p.detail});
  };
  prefixed.evaluation = [progress, prefix](const TraceEntry& entry, const CostBreakdown& costs) {
    char detail[64];
    std::snprintf(detail, sizeof(detail), "f_sum %.4f", costs.total);
    progress(Progress{prefix + "optimising, " + TraceStageName(entry.level),
                      static_cast<std::size_t>(entry.evaluation), 0, detail});
  };
  return prefixed;
}

std::string NotInBudget(double needed_s, double budget_s) {
  char text[200];
  std::snprintf(text, sizeof(text),
                "it would take about %.0f s more than the time budget allows "
                "(checks.time_budget_s, %.0f s)",
                needed_s, budget_s);
  return text;
}

// Whether a check that needs about needed_s more fits the time budget; says why not when not.
bool FitsBudget(double needed_s, const SelfCheckOptions& options, SteadyClock::time_point began,
                std::string* not_run) {
  const double overrun = SecondsSince(began) + needed_s - options.time_budget_s;
  if (overrun <= 0.0) return true;
  *not_run = NotInBudget(overrun, options.time_budget_s);
  return false;
}

// Moves a calibration that started at `start` so that it reads as one from `initial`: its change,
// its trace and its initial costs are the initial guess's (the kept start of the repeatability
// check is the result a user gets for their initial guess).
void RebaseOnInitial(const Eigen::Isometry3d& initial, const CalibrationResult& from_initial,
                     CalibrationResult* result) {
  const Eigen::Isometry3d start = result->initial_T_cam_vehicle;
  for (TraceEntry& entry : result->trace) {
    entry.delta = ExtrinsicDelta(initial, PerturbExtrinsic(start, entry.delta));
  }
  result->initial_T_cam_vehicle = initial;
  result->delta = ExtrinsicDelta(initial, result->T_cam_vehicle);
  result->initial_costs = from_initial.initial_costs;
}

// second against first, the second's T_cam_vehicle first turned by `second_to_first` (the
// partner camera's into the calibrated camera's).
void Compare(const Eigen::Isometry3d& first, const Eigen::Isometry3d& second_turned,
             ConsistencyCheck* check) {
  check->mismatch = ExtrinsicDelta(first, second_turned);
  check->mismatch_m = check->mismatch.head<3>().norm();
  check->mismatch_deg = RotationAngle(first * second_turned.inverse()) * kRadToDeg;
}

std::string NotConvergedMessage(const std::string& what, const CalibrationResult& result) {
  return what + " did not converge" + (result.message.empty() ? "" : ": " + result.message);
}

// The repeatability check's other starts; returns the index of the kept one in check->starts.
std::size_t RunStarts(const CalibrationProblem& problem, const Eigen::Isometry3d& initial,
                      const CalibrationOptions& options, const CalibrationCallbacks& callbacks,
                      SteadyClock::time_point began, std::vector<CalibrationResult>* results,
                      RepeatabilityCheck* check) {
  const SelfCheckOptions& checks = options.checks;
  const double per_start_s =
      StageSeconds(results->front(), "optimisation") + StageSeconds(results->front(), "cost curves");
  for (int k = 1; k < checks.starts; ++k) {
    if (!FitsBudget(per_start_s, checks, began, &check->not_run)) {
      check->not_run += "; " + std::to_string(k) + " of " + std::to_string(checks.starts) + " starts ran";
      break;
    }
    const Vector6d offset = RandomOffset(checks.start_offset_m, checks.start_offset_deg * kDegToRad,
                                         static_cast<std::uint64_t>(k));
    const std::string prefix =
        "check, start " + std::to_string(k + 1) + " of " + std::to_string(checks.starts) + ": ";
    results->push_back(Calibrate(problem, PerturbExtrinsic(initial, offset), options,
                                 PrefixedCallbacks(callbacks, prefix)));
    StartOutcome outcome;
    outcome.start_offset = offset;
    check->starts.push_back(outcome);
  }
  std::size_t kept = 0;
  for (std::size_t k = 0; k < results->size(); ++k) {
    StartOutcome& outcome = check->starts[k];
    const CalibrationResult& result = (*results)[k];
    outcome.delta = ExtrinsicDelta(initial, result.T_cam_vehicle);
    outcome.total = result.final_costs.total;
    outcome.converged = result.IsUsable();
    if (!outcome.converged) outcome.message = result.message;
    const bool lower = outcome.total < (*results)[kept].final_costs.total;
    if (outcome.converged && (!(*results)[kept].IsUsable() || lower)) kept = k;
  }
  check->starts[kept].kept = true;
  for (std::size_t k = 0; k < results->size(); ++k) {
    StartOutcome& outcome = check->starts[k];
    const Eigen::Isometry3d& at = (*results)[k].T_cam_vehicle;
    const Eigen::Isometry3d& best = (*results)[kept].T_cam_vehicle;
    outcome.from_kept = ExtrinsicDelta(best, at);
    outcome.from_kept_m = outcome.from_kept.head<3>().norm();
    outcome.from_kept_deg = RotationAngle(best * at.inverse()) * kRadToDeg;
    if (!outcome.converged) continue;
    ++check->converged;
    check->spread = check->spread.cwiseMax(outcome.from_kept.cwiseAbs());
    check->largest_m = std::max(check->largest_m, outcome.from_kept_m);
    check->largest_deg = std::max(check->largest_deg, outcome.from_kept_deg);
  }
  check->run = check->starts.size() > 1;
  if (!check->run && check->not_run.empty()) check->not_run = "one start only (--starts 1)";
  return kept;
}

// The images of `problem` in the order of their frames, split into every other one: two halves
// that each span the drive, each image's road mapped by its own stretch of scans.
std::pair<std::vector<std::size_t>, std::vector<std::size_t>> AlternateHalves(
    const CalibrationProblem& problem) {
  std::vector<std::size_t> order(problem.images().size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return problem.frames()[a] < problem.frames()[b];
  });
  std::pair<std::vector<std::size_t>, std::vector<std::size_t>> halves;
  for (std::size_t k = 0; k < order.size(); ++k) {
    (k % 2 == 0 ? halves.first : halves.second).push_back(order[k]);
  }
  return halves;
}

std::string FramesText(const CalibrationProblem& problem, const std::vector<std::size_t>& images) {
  std::string text = "frames";
  for (const std::size_t i : images) text += " " + std::to_string(problem.frames()[i]);
  return text;
}

void RunSplit(const CalibrationProblem& problem, const Eigen::Isometry3d& initial,
              const CalibrationOptions& options, const CalibrationCallbacks& callbacks,
              SteadyClock::time_point began, double full_search_s, ConsistencyCheck* check) {
  const auto [first, second] = AlternateHalves(problem);
  if (second.size() < 2) {
    check->not_run = "it needs at least 4 images, the calibration has " +
                     std::to_string(problem.images().size());
    return;
  }
  // A search's time grows with the images it renders.
  const double needed_s = full_search_s * static_cast<double>(problem.images().size() + 1) /
                          static_cast<double>(problem.images().size());
  if (!FitsBudget(needed_s, options.checks, began, &check->not_run)) return;
  const auto start = SteadyClock::now();
  CalibrationOptions quiet = options;
  quiet.sweep.enabled = false;  // the difference is the measurement, not the halves' curves
  check->first = FramesText(problem, first);
  check->second = FramesText(problem, second);
  const CalibrationProblem first_half(problem, first);
  const CalibrationResult a = Calibrate(first_half, initial, quiet,
                                        PrefixedCallbacks(callbacks, "check, first half: "));
  const CalibrationProblem second_half(problem, second);
  const CalibrationResult b = Calibrate(second_half, initial, quiet,
                                        PrefixedCallbacks(callbacks, "check, second half: "));
  check->run = true;
  check->converged = a.IsUsable() && b.IsUsable();
  if (!a.IsUsable()) check->message = NotConvergedMessage("the first half", a);
  if (!b.IsUsable()) {
    check->message += (check->message.empty() ? "" : "; ") + NotConvergedMessage("the second half", b);
  }
  Compare(a.T_cam_vehicle, b.T_cam_vehicle, check);
  check->seconds = SecondsSince(start);
}

void RunStereo(const Drive& drive, const Drive& partner, const Eigen::Isometry3d& initial,
               const CalibrationResult& kept, const CalibrationOptions& options,
               const CalibrationCallbacks& callbacks, SteadyClock::time_point began, double full_s,
               ConsistencyCheck* check) {
  if (!FitsBudget(full_s, options.checks, began, &check->not_run)) return;
  const auto start = SteadyClock::now();
  CalibrationOptions quiet = options;
  quiet.sweep.enabled = false;
  check->first = drive.camera_name;
  check->second = partner.camera_name;
  const double partner_x_m = drive.stereo.partner_x_m;
  const CalibrationResult b =
      Calibrate(partner, PartnerFromCamera(initial, partner_x_m), quiet,
                PrefixedCallbacks(callbacks, "check, " + partner.camera_name + ": "));
  check->run = true;
  check->converged = kept.IsUsable() && b.IsUsable();
  if (!b.IsUsable()) check->message = NotConvergedMessage(partner.camera_name, b);
  // The partner's result turned back into the calibrated camera by the known baseline.
  Eigen::Isometry3d baseline = Eigen::Isometry3d::Identity();
  baseline.translation() = Eigen::Vector3d(partner_x_m, 0.0, 0.0);
  Compare(kept.T_cam_vehicle, baseline * b.T_cam_vehicle, check);
  check->seconds = SecondsSince(start);
}

}  // namespace

Eigen::Isometry3d PartnerFromCamera(const Eigen::Isometry3d& T_cam_vehicle, double partner_x_m) {
  Eigen::Isometry3d T_partner_cam = Eigen::Isometry3d::Identity();
  T_partner_cam.translation() = Eigen::Vector3d(-partner_x_m, 0.0, 0.0);
  return T_partner_cam * T_cam_vehicle;
}

CalibrationResult CalibrateWithChecks(const Drive& drive, const Drive* partner,
                                      const Eigen::Isometry3d& initial_T_cam_vehicle,
                                      const CalibrationOptions& options,
                                      const CalibrationCallbacks& callbacks) {
  const auto began = SteadyClock::now();
  const CalibrationProblem problem(drive, options, callbacks.progress);
  std::vector<CalibrationResult> results;
  results.push_back(Calibrate(problem, initial_T_cam_vehicle, options, callbacks));
  SelfCheckResults checks;
  if (results.front().status == CalibrationResult::Status::kFailed) {
    const std::string why = "the calibration failed";
    checks.repeatability.not_run = checks.stereo.not_run = checks.split.not_run = why;
    results.front().checks = checks;
    return results.front();
  }
  const double full_s = TotalSeconds(results.front());
  const double search_s = StageSeconds(results.front(), "optimisation");
  const auto checks_began = SteadyClock::now();

  auto step = SteadyClock::now();
  checks.repeatability.starts.push_back(StartOutcome{});  // the initial guess itself
  const std::size_t kept = RunStarts(problem, initial_T_cam_vehicle, options, callbacks, began,
                                     &results, &checks.repeatability);
  CalibrationResult result = results[kept];
  if (kept != 0) {
    RebaseOnInitial(initial_T_cam_vehicle, results.front(), &result);
    result.timings = results.front().timings;  // the kept start's search is in the checks' time
  }
  if (results.size() > 1) result.timings.push_back({"check: starts", SecondsSince(step)});

  if (!options.checks.stereo) {
    checks.stereo.not_run = "turned off (--no-stereo-check)";
  } else if (partner == nullptr) {
    checks.stereo.not_run = "the drive has no stereo partner";
  } else {
    RunStereo(drive, *partner, initial_T_cam_vehicle, result, options, callbacks, began, full_s,
              &checks.stereo);
    if (checks.stereo.run) result.timings.push_back({"check: stereo", checks.stereo.seconds});
  }

  if (!options.checks.split) {
    checks.split.not_run = "turned off (--no-split-check)";
  } else {
    RunSplit(problem, initial_T_cam_vehicle, options, callbacks, began, search_s, &checks.split);
    if (checks.split.run) result.timings.push_back({"check: split", checks.split.seconds});
  }
  checks.seconds = SecondsSince(checks_began);
  result.checks = checks;
  return result;
}

}  // namespace roadcalib
