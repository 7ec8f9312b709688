#include "calib/stereo/stereo_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "calib/cost/travel_direction_cost.h"
#include "calib/io/kitti_raw.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "render/common/angles.h"
#include "tests/calib/stereo/stereo_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// The simulated town is blocky and its walls plain: fewer corners than a real street holds, and
// they are followed over fewer frames at the test drive's half resolution.
TravelDirectionOptions SimulatedTownOptions() {
  TravelDirectionOptions options;
  options.motion.corner_quality = 0.001;
  options.motion.frame_gap = 3;
  options.motion.min_inliers = 30;
  return options;
}

std::vector<TravelPair> StraightDrivePairs(const TravelDirectionOptions& options) {
  const Drive& drive = test::StraightDrive();
  return MakeTravelPairs(EstimateDriveMotions(drive, options.motion), drive.trajectory, options);
}

TEST(StereoMotion, FollowsTheSimulatedCameraAsTheOdometryMovesIt) {
  const Drive& drive = test::StraightDrive();
  const TravelDirectionOptions options = SimulatedTownOptions();
  const std::vector<StereoMotion> motions = EstimateDriveMotions(drive, options.motion);
  ASSERT_GE(motions.size(), 5u);
  const Eigen::Isometry3d& truth = *drive.ground_truth_T_cam_vehicle;
  std::vector<double> length_ratios;
  for (const StereoMotion& motion : motions) {
    EXPECT_EQ(motion.second_frame - motion.first_frame, options.motion.frame_gap);
    EXPECT_GE(motion.inliers, options.motion.min_inliers);
    const Eigen::Isometry3d expected =
        truth * drive.trajectory.T_world_vehicle(motion.first_time_s).inverse() *
        drive.trajectory.T_world_vehicle(motion.second_time_s) * truth.inverse();
    length_ratios.push_back(motion.T_cam1_cam2.translation().norm() /
                            expected.translation().norm());
    EXPECT_LT(kRadToDeg * Eigen::AngleAxisd(motion.T_cam1_cam2.linear() *
                                            expected.linear().transpose())
                              .angle(),
              0.2)
        << "pair from frame " << motion.first_frame;
  }
  EXPECT_NEAR(Median(length_ratios), 1.0, 0.05);
}

TEST(TravelDirection, TheSimulatedCamerasDirectionIsTheOdometrysWithinHalfADegree) {
  // Its few corners, at half resolution and three frames apart, leave a few tenths of a degree.
  const Drive& drive = test::StraightDrive();
  const TravelDirectionOptions options = SimulatedTownOptions();
  const std::vector<TravelPair> pairs = StraightDrivePairs(options);
  ASSERT_GE(pairs.size(), 5u);
  std::vector<double> right, down;
  for (const TravelPair& pair : pairs) {
    const TravelResidual residual = TravelDirectionResidual(pair, *drive.ground_truth_T_cam_vehicle);
    right.push_back(residual.right_deg);
    down.push_back(residual.down_deg);
  }
  EXPECT_NEAR(Median(right), 0.0, 0.5);
  EXPECT_NEAR(Median(down), 0.0, 0.5);
}

// KITTI drive 0013 (a street with trees, parked and passing cars), its trajectory's positions from
// the OXTS's velocity, and the travel pairs of its left camera.
struct RealDrive {
  Drive drive;
  std::vector<TravelPair> pairs;
};
const RealDrive& Drive0013() {
  static const RealDrive real = [] {
    DriveLoadOptions load;
    load.oxts_positions = OxtsPositions::kVelocity;
    RealDrive r{LoadKittiRawDrive(test::KittiRawDrive("0013"), load), {}};
    const TravelDirectionOptions options;
    r.pairs = MakeTravelPairs(EstimateDriveMotions(r.drive, options.motion), r.drive.trajectory,
                              options);
    return r;
  }();
  return real;
}

// One test for both, as the pairs of a real drive take about 20 s to find (ctest runs each test
// in a process of its own).
TEST(TravelDirection, OnARealDriveTheCameraMovesAsTheOdometryAndFixesPitchAndYawButNotRoll) {
  const RealDrive& real = Drive0013();
  ASSERT_GE(real.pairs.size(), 40u);
  const Eigen::Isometry3d& truth = *real.drive.ground_truth_T_cam_vehicle;
  // At KITTI's calibration the camera moves as the OXTS's velocity says (medians over the pairs).
  std::vector<double> right, down;
  for (const TravelPair& pair : real.pairs) {
    const TravelResidual residual = TravelDirectionResidual(pair, truth);
    right.push_back(residual.right_deg);
    down.push_back(residual.down_deg);
  }
  EXPECT_NEAR(Median(right), 0.0, 0.15);
  EXPECT_NEAR(Median(down), 0.0, 0.1);

  const TravelDirectionOptions options;
  const double at_truth = TravelDirectionCost(real.pairs, truth, options);
  auto cost_turned = [&](int axis, double degrees) {
    Vector6d delta = Vector6d::Zero();
    delta[axis] = degrees * kDegToRad;
    return TravelDirectionCost(real.pairs, PerturbExtrinsic(truth, delta), options);
  };
  for (int axis : {4, 5}) {  // pitch, yaw: 0.3 degree costs most of its square
    for (double degrees : {-0.3, 0.3}) {
      EXPECT_GT(cost_turned(axis, degrees), at_truth + 0.04) << "axis " << axis << " " << degrees;
    }
  }
  // A turn about the direction of travel leaves the direction where it was.
  EXPECT_NEAR(cost_turned(3, 1.0), at_truth, 0.02);
  // Beyond the truncation every pair costs the same.
  EXPECT_NEAR(cost_turned(4, 5.0), options.truncation_deg * options.truncation_deg, 1e-9);
}

TEST(TravelDirection, ResidualsSayWhichWayTheOdometryPoints) {
  TravelPair pair;
  pair.camera_direction = Eigen::Vector3d::UnitZ();  // straight ahead of the camera
  // The vehicle moved 10 m forward; the camera looks along the vehicle's x (x right = -y_vehicle,
  // y down = -z_vehicle, z forward = x_vehicle), turned 0.5 degree to the left (yaw > 0).
  pair.T_vehicle1_vehicle2.translation() = Eigen::Vector3d(10.0, 0.0, 0.0);
  Eigen::Matrix3d cam_from_vehicle;
  cam_from_vehicle << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  Eigen::Isometry3d T_cam_vehicle = Eigen::Isometry3d::Identity();
  T_cam_vehicle.linear() =
      cam_from_vehicle * Eigen::AngleAxisd(-0.5 * kDegToRad, Eigen::Vector3d::UnitZ()).matrix();
  const TravelResidual residual = TravelDirectionResidual(pair, T_cam_vehicle);
  EXPECT_NEAR(residual.right_deg, 0.5, 1e-9);  // the camera looks left of where it goes
  EXPECT_NEAR(residual.down_deg, 0.0, 1e-9);
  EXPECT_NEAR(residual.angle_deg, 0.5, 1e-9);
}

}  // namespace
}  // namespace roadcalib
