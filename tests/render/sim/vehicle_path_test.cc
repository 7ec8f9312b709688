// The vehicle's motion and its 100 Hz odometry.
#include "render/sim/vehicle_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/geometry/rigid_transform.h"

namespace roadcalib::sim {
namespace {

TEST(VehiclePath, DrivesAtAboutTheSpeedWithGentleChanges) {
  const RoadCenterline road({{120.0, 0.0}});
  const DriveProfile profile;  // 10 m/s +- 10 %
  const VehiclePath path(road, profile);
  const Trajectory odometry = SampleOdometry(path, 10.0, 100.0, OdometryNoise{}, 1);
  ASSERT_EQ(odometry.size(), 1001u);
  double min_speed = 1e9;
  double max_speed = 0.0;
  double max_accel = 0.0;
  double previous_speed = -1.0;
  for (std::size_t k = 1; k < odometry.size(); ++k) {
    EXPECT_NEAR(odometry.times_s()[k] - odometry.times_s()[k - 1], 0.01, 1e-12);
    const double speed =
        (odometry.poses()[k].translation() - odometry.poses()[k - 1].translation()).norm() / 0.01;
    min_speed = std::min(min_speed, speed);
    max_speed = std::max(max_speed, speed);
    if (previous_speed > 0)
      max_accel = std::max(max_accel, std::abs(speed - previous_speed) / 0.01);
    previous_speed = speed;
  }
  EXPECT_GT(min_speed, 8.9);
  EXPECT_LT(max_speed, 11.1);
  EXPECT_GT(max_speed - min_speed, 1.0);  // the speed does change
  EXPECT_LT(max_accel, 1.5);              // gently
  EXPECT_NEAR(odometry.PathLengthM(0.0, 10.0), 100.0, 3.0);
  // Keeps its lane: 1.75 m right of the centreline, heading along the road.
  const Eigen::Isometry3d T = odometry.T_world_vehicle(5.0);
  EXPECT_NEAR(T.translation().y(), -1.75, 1e-9);
  EXPECT_NEAR(T.translation().z(), 0.0, 1e-9);
  EXPECT_NEAR(ToXyzRpy(T)[5], 0.0, 1e-9);
}

TEST(VehiclePath, FollowsACurve) {
  const RoadCenterline road({{20.0, 0.0}, {M_PI / 2 * 40.0, 1.0 / 40.0}, {20.0, 0.0}});
  DriveProfile profile;
  profile.speed_variation = 0.0;
  profile.start_m = 0.0;
  profile.lane_offset_m = 0.0;
  const VehiclePath path(road, profile);
  // After the quarter turn the vehicle heads along +y, 40 m left of its start line.
  const Eigen::Isometry3d T = path.T_world_vehicle((20.0 + M_PI / 2 * 40.0 + 10.0) / 10.0);
  EXPECT_NEAR(ToXyzRpy(T)[5], M_PI / 2, 1e-9);
  EXPECT_NEAR(T.translation().x(), 60.0, 1e-6);
  EXPECT_NEAR(T.translation().y(), 50.0, 1e-6);
}

TEST(VehiclePath, OdometryNoiseAndDriftMoveThePoses) {
  const RoadCenterline road({{120.0, 0.0}});
  const VehiclePath path(road, DriveProfile{});
  OdometryNoise noise;
  noise.yaw_drift_deg_per_s = 0.5;
  noise.translation_sigma_m = 0.01;
  const Trajectory clean = SampleOdometry(path, 5.0, 100.0, OdometryNoise{}, 1);
  const Trajectory noisy = SampleOdometry(path, 5.0, 100.0, noise, 1);
  const Trajectory again = SampleOdometry(path, 5.0, 100.0, noise, 1);
  const double end_error =
      (clean.poses().back().translation() - noisy.poses().back().translation()).norm();
  EXPECT_GT(end_error, 0.5);  // 2.5 degrees of heading over about 50 m
  EXPECT_LT(end_error, 5.0);
  EXPECT_TRUE(noisy.poses().back().isApprox(again.poses().back()));
}

}  // namespace
}  // namespace roadcalib::sim
