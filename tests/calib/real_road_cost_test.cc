// The calibration's cost on a real road: KITTI drive 0013, its scans cropped to the rear half
// (the LiDAR never sees what the camera sees), around KITTI's own calibration.
#include <gtest/gtest.h>

#include <string>

#include "calib/calibration_problem.h"
#include "calib/io/kitti_raw.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "render/common/angles.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

// f_sum at KITTI's calibration is lower than with the camera moved by the offsets below, each
// axis alone, to either side. Height, roll, pitch and yaw hold at 10 cm and half a degree; across
// the road, where the map's own lateral consistency is in question (docs/real-roads.md), the
// lowest f_sum lies within 10 cm, so it holds at 20 cm. Along the road, constrained only by dash
// ends, it is not asserted.
TEST(RealRoadCost, OnDrive0013FsumIsLowestNearKittisCalibration) {
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0013"), load);
  const CalibrationOptions options;
  const CalibrationProblem problem(drive, options);
  ASSERT_TRUE(problem.usable()) << problem.failure();
  CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
  const Eigen::Isometry3d truth = *drive.ground_truth_T_cam_vehicle;
  objective.HoldVisibilityAt(truth);
  const double at_truth = objective.Evaluate(truth).total;
  const double offsets[6] = {0.0, 0.2, 0.1, 0.5 * kDegToRad, 0.5 * kDegToRad, 0.5 * kDegToRad};
  for (int axis = 1; axis < 6; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Vector6d delta = Vector6d::Zero();
      delta[axis] = side * offsets[axis];
      const double moved = objective.Evaluate(PerturbExtrinsic(truth, delta)).total;
      EXPECT_GT(moved, at_truth) << "axis " << axis << " moved by " << delta[axis];
    }
  }
}

}  // namespace
}  // namespace roadcalib
