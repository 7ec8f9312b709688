// The report's verdict on a calibration: usable, doubtful or failed, with the reasons, so that a
// person sees at the top of the page whether to trust the result.
//
// The rule (documented in the report itself):
// - failed: the calibration failed (no road, no usable image, drive too short) or the optimiser
//   did not converge (including an optimum on the search bounds or a cost that did not fall);
// - doubtful: it converged, but at least one of
//     * most chosen images have few road markings (ImageSelection::few_markings),
//     * the error against a known ground truth exceeds max_error_m or max_error_deg,
//     * the cost is flat along an axis: its uncertainty reaches the sweep's range, the curve
//       never rose by SweepOptions::rise within it (poorly constrained),
//     * an axis' uncertainty exceeds max_uncertainty_m or max_uncertainty_deg,
//     * the estimate lies within bounds_margin of the optimiser's search bounds,
//     * the cost terms disagree: along some cost curve a term alone (weighted as in f_sum) is
//       lower away from the optimum by more than max_term_drop. Each term measures the same
//       extrinsic; where one would rather be elsewhere, f_sum's optimum is a compromise between
//       terms of which at least one is not lowest at the truth (on the simulator every term is
//       lowest at the optimum; on real roads NID and the edges pull aside when the map does not
//       look like the image);
// - usable: it converged and none of the above holds.
// Without cost curves (--no-sweep) the uncertainty is unknown: a note, not a doubt.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibrator.h"

namespace roadcalib {

struct VerdictOptions {
  double max_error_m = 0.05;          // against the ground truth, when known
  double max_error_deg = 0.3;
  double max_uncertainty_m = 0.10;    // per translation axis
  double max_uncertainty_deg = 1.0;   // per rotation axis
  double bounds_margin = 1e-3;        // m or rad from the optimiser's bounds
  double max_term_drop = 0.25;        // f_sum units: half the default significant rise
  bool Check() const {
    return max_error_m > 0 && max_error_deg > 0 && max_uncertainty_m > 0 &&
           max_uncertainty_deg > 0 && bounds_margin >= 0 && max_term_drop > 0;
  }
};

struct Verdict {
  enum class Level { kUsable, kDoubtful, kFailed };
  Level level = Level::kFailed;
  std::vector<std::string> reasons;  // why doubtful or failed; for usable, what was checked
  std::vector<std::string> notes;    // worth knowing, not changing the level
  std::string next_step;             // what to do about the first reason; empty when usable
};

std::string ToString(Verdict::Level level);  // "usable", "doubtful", "failed"

// Along a cost curve, a term that is lower away from the optimum than at it.
struct TermDisagreement {
  std::string term;
  int axis = 0;         // 0..5: x, y, z, roll, pitch, yaw
  double offset = 0.0;  // of the term's lowest sample from the optimum, metres or radians
  double drop = 0.0;    // the term's weighted value at the optimum less at that sample (> 0)
};

// Every (term, axis) of the result's cost curves whose term is lowest away from the optimum.
std::vector<TermDisagreement> TermDisagreements(const CalibrationResult& result);

// `truth`: the ground truth T_cam_vehicle when known. `options`: the calibration's options when
// known (the search bounds); otherwise the bounds check is skipped.
Verdict JudgeCalibration(const CalibrationResult& result,
                         const std::optional<Eigen::Isometry3d>& truth,
                         const std::optional<CalibrationOptions>& options,
                         const VerdictOptions& verdict_options = {});

}  // namespace roadcalib
