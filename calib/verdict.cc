#include "calib/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

Verdict JudgeCalibration(const CalibrationResult& result,
                         const std::optional<Eigen::Isometry3d>& truth,
                         const std::optional<CalibrationOptions>& options,
                         const VerdictOptions& verdict_options) {
  Verdict verdict;
  if (result.status != CalibrationResult::Status::kConverged) {
    verdict.level = Verdict::Level::kFailed;
    verdict.next_step = result.status == CalibrationResult::Status::kFailed
                            ? "fix what the reason names (the drive, its images, its length) and "
                              "calibrate again"
                            : "keep the initial guess; calibrate again from a closer start or with "
                              "wider search bounds";
    verdict.reasons.push_back(
        (result.status == CalibrationResult::Status::kFailed ? "the calibration failed: "
                                                             : "it did not converge: ") +
        (result.message.empty() ? std::string("no reason given") : result.message));
    return verdict;
  }
  std::vector<std::string> doubts;
  const auto advise = [&verdict](const std::string& step) {
    if (verdict.next_step.empty()) verdict.next_step = step;
  };
  if (result.selection.few_markings) {
    advise("record a drive with lane markings, dash ends or stop lines in view");
    doubts.push_back("few road markings in the chosen images" +
                     (result.selection.message.empty() ? std::string() : ": " + result.selection.message));
  }
  if (truth) {
    const ExtrinsicError error = ErrorAgainst(*truth, result.T_cam_vehicle);
    if (error.translation_m > verdict_options.max_error_m ||
        error.rotation_rad * kRadToDeg > verdict_options.max_error_deg) {
      doubts.push_back(Format("the error against the ground truth, %.3f m and %.3f deg, exceeds "
                              "%.3f m or %.2f deg",
                              error.translation_m, error.rotation_rad * kRadToDeg,
                              verdict_options.max_error_m, verdict_options.max_error_deg));
    }
  }
  if (result.sweeps.empty()) {
    verdict.notes.push_back("no cost curves were computed (--no-sweep): the uncertainty is unknown");
  } else {
    for (int axis = 0; axis < 6; ++axis) {
      const double range = SweepRange(result, axis);
      const double u = result.uncertainty[axis];
      const bool rotation = axis >= 3;
      const double scale = rotation ? kRadToDeg : 1.0;
      const char* unit = rotation ? "deg" : "m";
      if (range > 0 && u >= 0.999 * range) {
        advise(axis == 0 ? "x is not observed: record a drive with dash ends, stop lines or "
                           "crossings, or keep the initial guess's x"
                         : "keep the initial guess along the flat axis");
        doubts.push_back(std::string("the cost is flat along ") + kXyzRpyNames[axis] +
                         Format(": it does not rise within +-%.3g ", range * scale) + unit +
                         " (poorly constrained)");
      } else if (u * scale > (rotation ? verdict_options.max_uncertainty_deg
                                       : verdict_options.max_uncertainty_m)) {
        advise(axis == 0 ? "x is weakly observed: record a drive with dash ends, stop lines or "
                           "crossings"
                         : "record a longer drive with markings on both sides of the lane");
        doubts.push_back(std::string("a large uncertainty along ") + kXyzRpyNames[axis] +
                         Format(": %.3g ", u * scale) + unit);
      }
    }
  }
  // One line per term that would rather be elsewhere, naming every axis where it would.
  std::vector<std::string> term_names;
  std::vector<std::string> term_axes;
  for (const TermDisagreement& d : TermDisagreements(result)) {
    if (d.drop <= verdict_options.max_term_drop) continue;
    std::size_t k = 0;
    while (k < term_names.size() && term_names[k] != d.term) ++k;
    if (k == term_names.size()) {
      term_names.push_back(d.term);
      term_axes.emplace_back();
    }
    const double scale = d.axis >= 3 ? kRadToDeg : 1.0;
    term_axes[k] += std::string(term_axes[k].empty() ? "" : ", ") + kXyzRpyNames[d.axis] +
                    Format(" %+.3g ", d.offset * scale) + Unit(d.axis) + Format(" (%.2f lower)", d.drop);
  }
  for (std::size_t k = 0; k < term_names.size(); ++k) {
    advise("look at the overlays and at `roadcalib qa` of the estimate: the map does not look like "
           "the image (moving objects, shadows, worn paint, the odometry)");
    doubts.push_back("the cost terms disagree: " + term_names[k] + " alone is lowest away from the "
                     "optimum, along " + term_axes[k] +
                     Format(" (weighted; more than %.2f counts)", verdict_options.max_term_drop));
  }
  if (options) {
    const Vector6d margin =
        (options->minimizer.upper - result.delta).cwiseMin(result.delta - options->minimizer.lower);
    for (int axis = 0; axis < 6; ++axis) {
      if (margin[axis] < verdict_options.bounds_margin) {
        advise("start closer or widen optimizer.translation_bound_m / rotation_bound_deg");
        doubts.push_back(std::string("the estimate lies at the search bounds along ") +
                         kXyzRpyNames[axis]);
      }
    }
  }
  // The truth's own doubt is the last to advise on: the other reasons say why.
  if (truth && !doubts.empty()) {
    advise("compare the overlays at the estimate and at the ground truth; the other reasons say "
           "why they differ");
  }
  if (!result.message.empty() && doubts.empty()) verdict.notes.push_back(result.message);
  if (doubts.empty()) {
    verdict.level = Verdict::Level::kUsable;
    verdict.reasons.push_back("the optimiser converged inside its bounds");
    if (!result.sweeps.empty()) {
      verdict.reasons.push_back("the cost rises along every axis");
      verdict.reasons.push_back("every cost term is lowest at the optimum, or within " +
                                Format("%.2f", verdict_options.max_term_drop) + " of it");
    }
    if (truth) {
      verdict.reasons.push_back(Format("the error against the ground truth is within %.3f m and %.2f deg",
                                       verdict_options.max_error_m, verdict_options.max_error_deg));
    }
  } else {
    verdict.level = Verdict::Level::kDoubtful;
    verdict.reasons = std::move(doubts);
  }
  return verdict;
}

}  // namespace roadcalib
