// The objective's visible set: found at one pose, it serves moves of one parameter alone up to
// CalibrationOptions::visibility_hold_m and _rad (the cost curves hold it), and with its ray cast
// oversampled f_sum depends little on where it was found.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "calib/calibration_problem.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib {
namespace {

int ValidPixels(const CalibrationObjective& objective) {
  int valid = 0;
  for (const RenderedView& view : objective.views()) valid += cv::countNonZero(view.valid);
  return valid;
}

// Per move: valid pixels of the render over the set held at the truth, against the render over
// a set found at the moved pose.
std::vector<double> HeldOverFoundPixels(const CalibrationOptions& options) {
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d truth = *drive.ground_truth_T_cam_vehicle;
  const PyramidLevel& level = options.schedule.back();
  CalibrationObjective held(problem, options.costs, level, options);
  held.HoldVisibilityAt(truth);
  std::vector<double> ratios;
  for (int axis = 0; axis < 6; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Vector6d move = Vector6d::Zero();
      move[axis] = side * (axis < 3 ? options.visibility_hold_m : options.visibility_hold_rad);
      const Eigen::Isometry3d pose = PerturbExtrinsic(truth, move);
      CalibrationObjective found(problem, options.costs, level, options);
      held.Evaluate(pose);
      found.Evaluate(pose);
      ratios.push_back(static_cast<double>(ValidPixels(held)) / ValidPixels(found));
    }
  }
  return ratios;
}

TEST(CalibrationObjective, AHeldVisibleSetServesOneParameterMovedUpToTheHoldDistance) {
  // With the default margin the held set draws (nearly) every pixel a set found at the moved
  // pose draws. Without a margin the same moves lose road at the image borders: the check can
  // tell a set that does not cover the move. (Further, 0.5 m up, the held set loses 2.5 %
  // whatever the margin: discs hidden by their neighbours from one height show from another.)
  CalibrationOptions options;
  for (double ratio : HeldOverFoundPixels(options)) EXPECT_GT(ratio, 0.98);
  options.visibility_margin_px = 0;
  const std::vector<double> unwidened = HeldOverFoundPixels(options);
  EXPECT_LT(*std::min_element(unwidened.begin(), unwidened.end()), 0.95);
}

// f_sum at the truth through visible sets found at it and at poses 0.05 degree off it in roll,
// pitch and yaw either side: the largest minus the least.
double SpreadOfFsumOverWhereTheSetWasFound(const CalibrationProblem& problem,
                                           const Eigen::Isometry3d& truth,
                                           const CalibrationOptions& options) {
  std::vector<Vector6d> moves = {Vector6d::Zero()};
  for (int axis = 3; axis < 6; ++axis) {
    for (double side : {-1.0, 1.0}) {
      moves.push_back(Vector6d::Zero());
      moves.back()[axis] = side * 0.05 * M_PI / 180.0;
    }
  }
  std::vector<double> totals;
  for (const Vector6d& move : moves) {
    CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
    objective.HoldVisibilityAt(PerturbExtrinsic(truth, move));
    totals.push_back(objective.Evaluate(truth).total);
  }
  return *std::max_element(totals.begin(), totals.end()) -
         *std::min_element(totals.begin(), totals.end());
}

TEST(CalibrationObjective, WhereTheVisibleSetWasFoundMovesFsumLittleWithTheRayCastOversampled) {
  // One ray a render pixel makes the set's own pose special (CalibrationOptions::
  // visibility_oversampling): f_sum at one pose then depends on where the set was found, about
  // twice as much as with the default oversampling. The map's laser-gain normalisation
  // (calib/map/laser_gain.h) changes the road's intensities, and with them both spreads: this
  // test is about the visible set, so it measures the map without it.
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options;
  options.map.laser_gain.enabled = false;
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d truth = *drive.ground_truth_T_cam_vehicle;
  const double oversampled = SpreadOfFsumOverWhereTheSetWasFound(problem, truth, options);
  options.visibility_oversampling = 1.0;
  const double one_ray_a_pixel = SpreadOfFsumOverWhereTheSetWasFound(problem, truth, options);
  std::printf("spread of f_sum: %.4f oversampled, %.4f one ray a pixel\n", oversampled,
              one_ray_a_pixel);
  EXPECT_LT(oversampled, 0.07);
  EXPECT_GT(one_ray_a_pixel, 1.8 * oversampled);
}

}  // namespace
}  // namespace roadcalib
