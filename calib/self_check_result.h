// What the self-checks of a calibration found (calib/self_checks.h): the measurements that need
// no ground truth and that the verdict (calib/verdict.h) reads. Each check is either run, with
// its measurement, or not, with the reason (turned off, no stereo pair, the time budget).
#pragma once

#include <string>
#include <vector>

#include "render/geometry/rigid_transform.h"

namespace roadcalib {

// One calibration of the repeatability check, from the initial guess moved by `start_offset`.
struct StartOutcome {
  Vector6d start_offset = Vector6d::Zero();  // vehicle axes, metres and radians
  Vector6d delta = Vector6d::Zero();         // the result from the initial guess
  double total = 0.0;                        // f_sum at the result, final level
  bool converged = false;
  std::string message;  // why it did not converge
  bool kept = false;    // the lowest f_sum of the converged starts: the calibration's result
  Vector6d from_kept = Vector6d::Zero();  // the result less the kept one's (ExtrinsicDelta)
  double from_kept_m = 0.0;               // |translation| of from_kept
  double from_kept_deg = 0.0;             // the rotation between the two, degrees
};

struct RepeatabilityCheck {
  bool run = false;
  std::string not_run;  // why it did not run
  std::vector<StartOutcome> starts;  // the first from the initial guess itself
  Vector6d spread = Vector6d::Zero();  // per axis, the largest |from_kept| of a converged start
  double largest_m = 0.0;    // the largest from_kept_m of a converged start
  double largest_deg = 0.0;  // ... and from_kept_deg
  int converged = 0;         // how many starts converged
};

// Two calibrations that should differ by a known transform: the stereo partner against the
// calibrated camera (the baseline), or the two halves of the images against each other (none).
struct ConsistencyCheck {
  bool run = false;
  std::string not_run;
  std::string first, second;  // what was calibrated ("left camera", "frames 10-40")
  bool converged = false;     // both calibrations
  std::string message;        // why one of them did not converge
  // The two results' relative transform against the one expected, as ExtrinsicDelta of the
  // second's T_cam_vehicle (turned into the first camera) from the first's: vehicle axes.
  Vector6d mismatch = Vector6d::Zero();
  double mismatch_m = 0.0;
  double mismatch_deg = 0.0;
  double seconds = 0.0;
};

struct SelfCheckResults {
  RepeatabilityCheck repeatability;
  ConsistencyCheck stereo;  // the partner camera calibrated on its own
  ConsistencyCheck split;   // every other image against the rest
  double seconds = 0.0;     // all the checks' calibrations together
};

}  // namespace roadcalib
