// The verdict on a calibration: usable, doubtful or failed, from checks that need no ground
// truth, so that the verdict on a drive with a truth is the one a user without it gets (the
// error against a known truth is reported beside it, calibration.json's "error").
//
// The checks (docs/verdict.md), each passed, failed or not run:
//   search:        the optimiser converged inside its bounds and the cost fell;
//   markings:      most chosen images show lines that vote for the vanishing point;
//   optimum:       f_sum at the optimum is the lowest point of every cost curve around it
//                  (within max_optimum_drop);
//   observability: f_sum rises by the significant rise within every cost curve; a flat axis is
//                  named with the road that would fix it;
//   uncertainty:   every axis' uncertainty within max_uncertainty_m or _deg;
//   terms agree:   along no cost curve is one term alone (weighted as in f_sum) lower away from
//                  the optimum by more than max_term_drop. Each term measures the same extrinsic;
//                  where one would rather be elsewhere, f_sum's optimum is a compromise between
//                  terms of which at least one is not lowest at the truth (on the simulator every
//                  term is lowest at the optimum; on real roads NID and the edges pull aside when
//                  the map does not look like the image);
//   repeatability: the starts around the initial guess all converged within max_start_spread_m
//                  and _deg of the result;
//   stereo:        the partner camera, calibrated on its own, lies at the baseline within
//                  max_stereo_mismatch_m and _deg;
//   split:         every other image and the rest, each calibrated, agree within
//                  max_split_mismatch_m and _deg.
// The level: failed when the search failed or did not converge; usable when every check passed;
// doubtful otherwise (a check that did not run, without cost curves or within the time budget,
// is not a pass).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibrator.h"

namespace roadcalib {

struct VerdictOptions {
  double max_uncertainty_m = 0.10;    // per translation axis
  double max_uncertainty_deg = 1.0;   // per rotation axis
  double max_term_drop = 0.25;        // f_sum units: half the default significant rise
  double max_optimum_drop = 0.05;     // f_sum units: above the nearest-disc bumps (0.01-0.03)
  // Repeatability: every converged start this close to the result (the accuracy a usable result
  // should have).
  double max_start_spread_m = 0.02;
  double max_start_spread_deg = 0.1;
  // Stereo: the partner against the baseline, two independent calibrations' errors together.
  double max_stereo_mismatch_m = 0.04;
  double max_stereo_mismatch_deg = 0.2;
  // Split: each half has half the images.
  double max_split_mismatch_m = 0.05;
  double max_split_mismatch_deg = 0.25;
  // The rise of f_sum the calibration's cost curves and uncertainty were measured with
  // (CalibrationOptions::sweep.rise); the observability and uncertainty checks word it.
  double significant_rise = SweepOptions{}.rise;
  bool Check() const {
    return significant_rise > 0 && max_uncertainty_m > 0 && max_uncertainty_deg > 0 && max_term_drop > 0 &&
           max_optimum_drop > 0 && max_start_spread_m > 0 && max_start_spread_deg > 0 &&
           max_stereo_mismatch_m > 0 && max_stereo_mismatch_deg > 0 &&
           max_split_mismatch_m > 0 && max_split_mismatch_deg > 0;
  }
};

// The default thresholds with the calibration's own significant rise.
VerdictOptions VerdictOptionsFor(const CalibrationOptions& options);

// One check of the verdict.
struct VerdictCheck {
  enum class State { kPassed, kFailed, kNotRun };
  std::string name;  // "search", "markings", "optimum", ... (the list above)
  State state = State::kNotRun;
  std::string detail;     // what it found, or why it did not run
  std::string next_step;  // what to do when it failed or did not run
};

std::string ToString(VerdictCheck::State state);  // "passed", "failed", "not run"

struct Verdict {
  enum class Level { kUsable, kDoubtful, kFailed };
  Level level = Level::kFailed;
  std::vector<VerdictCheck> checks;  // in the order of the list above
  std::vector<std::string> reasons;  // the failed and not-run checks' details; for usable, the passed
  std::vector<std::string> notes;    // worth knowing, not changing the level
  std::string next_step;             // of the first check that failed or did not run
  const VerdictCheck* Find(const std::string& name) const;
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

Verdict JudgeCalibration(const CalibrationResult& result, const VerdictOptions& options = {});

}  // namespace roadcalib
