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

TEST(VehiclePath, AnInsOdometryWandersByCentimetresWithoutDrifting) {
  const RoadCenterline road({{200.0, 0.0}});
  const VehiclePath path(road, DriveProfile{});
  const OdometryNoise ins = OdometryNoise::Ins();
  const Trajectory clean = SampleOdometry(path, 12.0, 100.0, OdometryNoise{}, 1);
  const Trajectory noisy = SampleOdometry(path, 12.0, 100.0, ins, 1);
  double sum2 = 0.0, max_rotation = 0.0, max_step = 0.0;
  const std::size_t n = clean.poses().size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Isometry3d error = clean.poses()[k].inverse() * noisy.poses()[k];
    sum2 += error.translation().squaredNorm() / 3.0;
    max_rotation = std::max(max_rotation, Eigen::AngleAxisd(error.linear()).angle());
    if (k > 0) {
      const Eigen::Isometry3d previous = clean.poses()[k - 1].inverse() * noisy.poses()[k - 1];
      max_step = std::max(max_step, (error.translation() - previous.translation()).norm());
    }
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(n));
  // About 1-2 cm and 0.02 degree per axis, smooth from one 100 Hz sample to the next (a few
  // millimetres of white noise), and no drift: the end is as close as the rest.
  EXPECT_GT(rms, 0.005);
  EXPECT_LT(rms, 0.025);
  EXPECT_LT(max_rotation * 180.0 / M_PI, 0.15);
  EXPECT_LT(max_step, 0.02);
  const double end_error =
      (clean.poses().back().translation() - noisy.poses().back().translation()).norm();
  EXPECT_LT(end_error, 0.08);
}

TEST(VehiclePath, ALidarOdometryDriftsByAboutHalfAPercent) {
  const RoadCenterline road({{200.0, 0.0}});
  const VehiclePath path(road, DriveProfile{});
  const Trajectory clean = SampleOdometry(path, 12.0, 100.0, OdometryNoise{}, 1);
  const Trajectory noisy = SampleOdometry(path, 12.0, 100.0, OdometryNoise::LidarOdometry(), 1);
  const double travelled =
      (clean.poses().back().translation() - clean.poses().front().translation()).norm();
  const double end_error =
      (clean.poses().back().translation() - noisy.poses().back().translation()).norm();
  EXPECT_GT(end_error / travelled, 0.003);
  EXPECT_LT(end_error / travelled, 0.02);
}

}  // namespace
}  // namespace roadcalib::sim
