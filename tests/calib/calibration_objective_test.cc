// The objective's visible set: found at one pose, it serves moves of one parameter alone up to
// CalibrationOptions::visibility_hold_m and _rad (the cost curves hold it).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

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

}  // namespace
}  // namespace roadcalib
