#include "calib/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "calib/calibration_json.h"
#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b, c, d);
  return text;
}

// The sweep's half range of an axis (metres or radians), 0 when it was not swept.
double SweepRange(const CalibrationResult& result, int axis) {
  double range = 0.0;
  for (const CostSweep& sweep : result.sweeps) {
    if (sweep.axis != axis) continue;
    for (const double offset : sweep.offsets) range = std::max(range, std::abs(offset));
  }
  return range;
}

const char* Unit(int axis) { return axis >= 3 ? "deg" : "m"; }

double Scale(int axis) { return axis >= 3 ? kRadToDeg : 1.0; }

// "x +0.1 m" for an offset along an axis (metres or radians).
std::string AxisOffset(int axis, double offset) {
  return std::string(kXyzRpyNames[axis]) + Format(" %+.3g ", offset * Scale(axis)) + Unit(axis);
}

VerdictCheck Passed(const std::string& name, const std::string& detail) {
  return {name, VerdictCheck::State::kPassed, detail, {}};
}
VerdictCheck FailedCheck(const std::string& name, const std::string& detail,
                         const std::string& next_step) {
  return {name, VerdictCheck::State::kFailed, detail, next_step};
}
VerdictCheck NotRun(const std::string& name, const std::string& detail,
                    const std::string& next_step) {
  return {name, VerdictCheck::State::kNotRun, detail, next_step};
}

VerdictCheck SearchCheck(const CalibrationResult& result) {
  switch (result.status) {
    case CalibrationResult::Status::kConverged:
      return Passed("search", "the optimiser converged inside its bounds and f_sum fell from " +
                                  Format("%.4f to %.4f", result.initial_costs.total,
                                         result.final_costs.total));
    case CalibrationResult::Status::kNotConverged:
      return FailedCheck("search", "it did not converge: " + (result.message.empty()
                                                                 ? std::string("no reason given")
                                                                 : result.message),
                         "keep the initial guess; calibrate again from a closer start or with "
                         "wider search bounds");
    case CalibrationResult::Status::kFailed: break;
  }
  return FailedCheck("search", "the calibration failed: " + (result.message.empty()
                                                                ? std::string("no reason given")
                                                                : result.message),
                     "fix what the reason names (the drive, its images, its length) and "
                     "calibrate again");
}

VerdictCheck MarkingsCheck(const CalibrationResult& result) {
  if (result.status == CalibrationResult::Status::kFailed && result.selection.images.empty()) {
    return NotRun("markings", "no image was analysed", {});
  }
  if (result.selection.few_markings) {
    return FailedCheck("markings",
                       "few road markings in the chosen images" +
                           (result.selection.message.empty() ? std::string()
                                                             : ": " + result.selection.message),
                       "record a drive with lane markings, dash ends or stop lines in view");
  }
  return Passed("markings", "the chosen images show road markings");
}

// The checks that read the cost curves, when there are none.
std::vector<VerdictCheck> WithoutCurves() {
  const std::string why = "not measured: no cost curves were computed (--no-sweep)";
  const std::string next = "calibrate without --no-sweep";
  return {NotRun("optimum", why, next), NotRun("observability", why, next),
          NotRun("uncertainty", why, next), NotRun("terms agree", why, next)};
}

VerdictCheck OptimumCheck(const CalibrationResult& result, const VerdictOptions& options) {
  std::string lower;
  for (const CostSweep& sweep : result.sweeps) {
    if (sweep.offsets.empty() || sweep.total.size() != sweep.offsets.size()) continue;
    std::size_t at_optimum = 0;
    for (std::size_t i = 1; i < sweep.offsets.size(); ++i) {
      if (std::abs(sweep.offsets[i]) < std::abs(sweep.offsets[at_optimum])) at_optimum = i;
    }
    const auto lowest = static_cast<std::size_t>(
        std::min_element(sweep.total.begin(), sweep.total.end()) - sweep.total.begin());
    const double drop = sweep.total[at_optimum] - sweep.total[lowest];
    if (drop > options.max_optimum_drop) {
      lower += (lower.empty() ? "" : ", ") + AxisOffset(sweep.axis, sweep.offsets[lowest]) +
               Format(" (%.2f lower)", drop);
    }
  }
  if (lower.empty()) {
    return Passed("optimum", "f_sum is lowest at the optimum along every cost curve (within " +
                                 Format("%.2f)", options.max_optimum_drop));
  }
  return FailedCheck("optimum",
                     "f_sum is lower away from the optimum along " + lower +
                         ": the search stopped beside a lower cost",
                     "calibrate again from the lower point (--init), or with more starts "
                     "(--starts)");
}

// What kind of road fixes an axis that the cost does not.
std::string FixedBy(int axis) {
  switch (axis) {
    case 0: return "dash ends, stop lines and crossings fix x";
    case 1:
    case 5: return "lane lines on both sides of the lane fix y and yaw";
    default: return "a flat road in view of every image fixes height, roll and pitch";
  }
}

VerdictCheck ObservabilityCheck(const CalibrationResult& result, const SweepOptions& sweep) {
  std::string flat;
  std::string next_step;
  for (int axis = 0; axis < 6; ++axis) {
    const double range = SweepRange(result, axis);
    if (!(range > 0 && result.uncertainty[axis] >= 0.999 * range)) continue;
    flat += (flat.empty() ? "" : "; ") + std::string(kXyzRpyNames[axis]) +
            Format(" (it does not rise within +-%.3g ", range * Scale(axis)) + Unit(axis) +
            "; " + FixedBy(axis) + ")";
    if (next_step.empty()) {
      next_step = axis == 0 ? "x is not observed: record a drive with dash ends, stop lines or "
                              "crossings, or keep the initial guess's x"
                            : "keep the initial guess along the flat axis; " + FixedBy(axis);
    }
  }
  if (flat.empty()) {
    return Passed("observability", Format("f_sum rises by the significant rise (%.2g) along every "
                                          "axis within its cost curve",
                                          sweep.rise));
  }
  return FailedCheck("observability", "the cost is flat (poorly constrained) along " + flat,
                     next_step);
}

VerdictCheck UncertaintyCheck(const CalibrationResult& result, const VerdictOptions& options,
                              const SweepOptions& sweep) {
  std::string large;
  std::string all;
  bool x_large = false;
  for (int axis = 0; axis < 6; ++axis) {
    const double u = result.uncertainty[axis] * Scale(axis);
    const bool rotation = axis >= 3;
    const double limit = rotation ? options.max_uncertainty_deg : options.max_uncertainty_m;
    const std::string text =
        std::string(kXyzRpyNames[axis]) +
        (rotation ? Format(" %.3f deg", u) : Format(" %.1f cm", 100.0 * u));
    all += (all.empty() ? "" : ", ") + text;
    if (u > limit) {
      large += (large.empty() ? "" : ", ") + text;
      x_large = x_large || axis == 0;
    }
  }
  const std::string meaning = Format(" (per axis, the offset at which f_sum has risen by %.2g)",
                                     sweep.rise);
  if (large.empty()) {
    return Passed("uncertainty", "every axis within " +
                                     Format("%.0f cm and %.2g deg: ", 100.0 * options.max_uncertainty_m,
                                            options.max_uncertainty_deg) +
                                     all + meaning);
  }
  return FailedCheck("uncertainty", "a large uncertainty along " + large + meaning,
                     x_large ? "x is weakly observed: record a drive with dash ends, stop lines "
                               "or crossings"
                             : "record a longer drive with markings on both sides of the lane");
}

VerdictCheck TermsCheck(const CalibrationResult& result, const VerdictOptions& options) {
  // One part per term that would rather be elsewhere, naming every axis where it would.
  std::vector<std::string> term_names;
  std::vector<std::string> term_axes;
  for (const TermDisagreement& d : TermDisagreements(result)) {
    if (d.drop <= options.max_term_drop) continue;
    std::size_t k = 0;
    while (k < term_names.size() && term_names[k] != d.term) ++k;
    if (k == term_names.size()) {
      term_names.push_back(d.term);
      term_axes.emplace_back();
    }
    term_axes[k] += std::string(term_axes[k].empty() ? "" : ", ") + AxisOffset(d.axis, d.offset) +
                    Format(" (%.2f lower)", d.drop);
  }
  if (term_names.empty()) {
    return Passed("terms agree", "every cost term is lowest at the optimum, or within " +
                                     Format("%.2f", options.max_term_drop) + " of it");
  }
  std::string detail = "the cost terms disagree:";
  for (std::size_t k = 0; k < term_names.size(); ++k) {
    detail += std::string(k == 0 ? " " : "; ") + term_names[k] +
              " alone is lowest away from the optimum, along " + term_axes[k];
  }
  detail += Format(" (weighted; more than %.2f counts)", options.max_term_drop);
  return FailedCheck("terms agree", detail,
                     "look at the overlays and at `roadcalib qa` of the estimate: the map does "
                     "not look like the image (moving objects, shadows, worn paint, the odometry)");
}

std::string SpreadText(const Vector6d& spread) {
  std::string text;
  for (int axis = 0; axis < 6; ++axis) {
    text += (axis == 0 ? "" : ", ") + std::string(kXyzRpyNames[axis]) +
            (axis >= 3 ? Format(" %.3f deg", spread[axis] * kRadToDeg)
                       : Format(" %.1f cm", 100.0 * spread[axis]));
  }
  return text;
}

// Why a self-check did not run; a plain Calibrate, which runs none, gives no reason.
std::string OrNotRun(const std::string& why) {
  return why.empty() ? "a calibration without its self-checks" : why;
}

VerdictCheck RepeatabilityVerdict(const RepeatabilityCheck& check, const VerdictOptions& options) {
  const std::string next_more = "calibrate with more time (checks.time_budget_s) or --starts 3";
  if (!check.run) return NotRun("repeatability", OrNotRun(check.not_run), next_more);
  const int starts = static_cast<int>(check.starts.size());
  const std::string partial = check.not_run.empty() ? "" : " (" + check.not_run + ")";
  if (check.converged < starts) {
    return FailedCheck("repeatability",
                       Format("%.0f of %.0f starts around the initial guess did not converge",
                              starts - check.converged, starts) + partial,
                       "start closer to the truth (a measured mounting) or record a drive with "
                       "more markings");
  }
  const std::string found =
      Format("%.0f starts ended within %.1f cm and %.3f deg of the result (per axis ", starts,
             100.0 * check.largest_m, check.largest_deg) + SpreadText(check.spread) + ")" + partial;
  if (check.largest_m > options.max_start_spread_m ||
      check.largest_deg > options.max_start_spread_deg) {
    return FailedCheck("repeatability",
                       found + Format("; more than %.1f cm or %.2f deg counts",
                                      100.0 * options.max_start_spread_m,
                                      options.max_start_spread_deg),
                       "the cost has several minima near the result: record a drive with more "
                       "markings, or keep the start whose cost is lowest (the result)");
  }
  if (!check.not_run.empty()) {
    return NotRun("repeatability", found, next_more);
  }
  return Passed("repeatability", found);
}

VerdictCheck ConsistencyVerdict(const std::string& name, const ConsistencyCheck& check,
                                double max_m, double max_deg, const std::string& against,
                                const std::string& next_step) {
  if (!check.run) {
    return NotRun(name, OrNotRun(check.not_run),
                  "calibrate with more time (checks.time_budget_s) and the check on");
  }
  if (!check.converged) {
    return FailedCheck(name, check.message.empty() ? "a calibration did not converge" : check.message,
                       next_step);
  }
  const std::string found =
      check.second + Format(" lies %.1f cm and %.3f deg from ", 100.0 * check.mismatch_m,
                            check.mismatch_deg) +
      against + " (per axis " + SpreadText(check.mismatch.cwiseAbs()) + ")";
  if (check.mismatch_m > max_m || check.mismatch_deg > max_deg) {
    return FailedCheck(name, found + Format("; more than %.1f cm or %.2f deg counts", 100.0 * max_m,
                                            max_deg),
                       next_step);
  }
  return Passed(name, found);
}

}  // namespace

std::vector<TermDisagreement> TermDisagreements(const CalibrationResult& result) {
  std::vector<TermDisagreement> found;
  for (const CostSweep& sweep : result.sweeps) {
    if (sweep.offsets.empty()) continue;
    std::size_t at_optimum = 0;
    for (std::size_t i = 1; i < sweep.offsets.size(); ++i) {
      if (std::abs(sweep.offsets[i]) < std::abs(sweep.offsets[at_optimum])) at_optimum = i;
    }
    for (std::size_t t = 0; t < sweep.names.size() && t < sweep.terms.size(); ++t) {
      const TermValue* term = result.final_costs.Find(sweep.names[t]);
      const std::vector<double>& values = sweep.terms[t];
      if (term == nullptr || values.size() != sweep.offsets.size()) continue;
      const auto lowest = static_cast<std::size_t>(
          std::min_element(values.begin(), values.end()) - values.begin());
      const double drop = term->weight * (values[at_optimum] - values[lowest]);
      if (drop > 0.0) found.push_back({sweep.names[t], sweep.axis, sweep.offsets[lowest], drop});
    }
  }
  return found;
}

std::string ToString(Verdict::Level level) {
  switch (level) {
    case Verdict::Level::kUsable: return "usable";
    case Verdict::Level::kDoubtful: return "doubtful";
    case Verdict::Level::kFailed: return "failed";
  }
  return "unknown";
}

std::string ToString(VerdictCheck::State state) {
  switch (state) {
    case VerdictCheck::State::kPassed: return "passed";
    case VerdictCheck::State::kFailed: return "failed";
    case VerdictCheck::State::kNotRun: return "not run";
  }
  return "unknown";
}

const VerdictCheck* Verdict::Find(const std::string& name) const {
  for (const VerdictCheck& check : checks) {
    if (check.name == name) return &check;
  }
  return nullptr;
}

VerdictOptions VerdictOptionsFor(const CalibrationOptions& options) {
  VerdictOptions verdict;
  verdict.significant_rise = options.sweep.rise;
  return verdict;
}

Verdict JudgeCalibration(const CalibrationResult& result, const VerdictOptions& options) {
  Verdict verdict;
  SweepOptions sweep;  // the significant rise the uncertainty is defined by
  sweep.rise = options.significant_rise;
  verdict.checks.push_back(SearchCheck(result));
  verdict.checks.push_back(MarkingsCheck(result));
  if (result.sweeps.empty()) {
    for (VerdictCheck& check : WithoutCurves()) verdict.checks.push_back(std::move(check));
  } else {
    verdict.checks.push_back(OptimumCheck(result, options));
    verdict.checks.push_back(ObservabilityCheck(result, sweep));
    verdict.checks.push_back(UncertaintyCheck(result, options, sweep));
    verdict.checks.push_back(TermsCheck(result, options));
  }
  verdict.checks.push_back(RepeatabilityVerdict(result.checks.repeatability, options));
  verdict.checks.push_back(ConsistencyVerdict(
      "stereo", result.checks.stereo, options.max_stereo_mismatch_m,
      options.max_stereo_mismatch_deg, "where the baseline puts it",
      "the two cameras disagree: look at both cameras' overlays (`roadcalib qa --camera`); the map "
      "or the odometry may not look like the road"));
  verdict.checks.push_back(ConsistencyVerdict(
      "split", result.checks.split, options.max_split_mismatch_m, options.max_split_mismatch_deg,
      "the result of " + result.checks.split.first,
      "the images disagree: look at each image's overlay; the odometry may drift along the drive"));

  bool all_passed = true;
  for (const VerdictCheck& check : verdict.checks) {
    all_passed = all_passed && check.state == VerdictCheck::State::kPassed;
  }
  if (result.status != CalibrationResult::Status::kConverged) {
    verdict.level = Verdict::Level::kFailed;
  } else {
    verdict.level = all_passed ? Verdict::Level::kUsable : Verdict::Level::kDoubtful;
  }
  // The failed checks first, then those that did not run: each with what it says.
  for (const auto state : {VerdictCheck::State::kFailed, VerdictCheck::State::kNotRun}) {
    for (const VerdictCheck& check : verdict.checks) {
      if (check.state != state) continue;
      verdict.reasons.push_back(check.name + (state == VerdictCheck::State::kNotRun ? " (not run)" : "") +
                                ": " + check.detail);
      if (verdict.next_step.empty()) verdict.next_step = check.next_step;
    }
  }
  if (all_passed) {
    for (const VerdictCheck& check : verdict.checks) verdict.reasons.push_back(check.name + ": " + check.detail);
    if (!result.message.empty()) verdict.notes.push_back(result.message);
  }
  return verdict;
}

}  // namespace roadcalib
