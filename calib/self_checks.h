// A calibration with its self-checks (docs/verdict.md): what a user without a ground truth can
// measure of how far to trust a result, by calibrating more than once.
//
//   repeatability: the calibration from the initial guess and from options.checks.starts - 1
//                  seeded starts around it (within the initial guess's expected error); the
//                  lowest f_sum of those that converged is the result, and the spread of the
//                  others about it the measurement (the paper's Fig. 9 in one run);
//   stereo:        the stereo partner calibrated on its own from the same initial guess (moved
//                  by the baseline), and the two results against the known baseline (the paper's
//                  Table I in every run);
//   split:         every other image (in time) against the rest, each half calibrated from the
//                  initial guess, and their difference.
// The checks' calibrations share the first one's map (the stereo partner builds its own) and
// run only while the time budget allows; a check that does not run says why.
#pragma once

#include <Eigen/Geometry>

#include "calib/calibrator.h"

namespace roadcalib {

// `partner`: the same drive with the stereo partner as the calibrated camera, or null when there
// is none (the stereo check then does not run). The result is Calibrate's for the kept start,
// with result.checks filled; result.timings gain the checks' stages.
CalibrationResult CalibrateWithChecks(const Drive& drive, const Drive* partner,
                                      const Eigen::Isometry3d& initial_T_cam_vehicle,
                                      const CalibrationOptions& options,
                                      const CalibrationCallbacks& callbacks = {});

// The partner's T_cam_vehicle of a rectified pair whose partner sits partner_x_m along the
// camera's x axis: the initial guess of the stereo check and what its result should be.
Eigen::Isometry3d PartnerFromCamera(const Eigen::Isometry3d& T_cam_vehicle, double partner_x_m);

}  // namespace roadcalib
