// The registration of a simulated drive's scans: with the LiDAR's mounting told wrong by a known
// rotation, the scans' motions reveal it, and the corrected trajectory makes the map sharp again.
#include "calib/map/scan_registration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

Eigen::Matrix3d YawPitch(double yaw_deg, double pitch_deg) {
  return (Eigen::AngleAxisd(yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kDegToRad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

TEST(ScanRegistration, FindsAMountingErrorOfTheLidarAndSharpensTheMap) {
  Drive drive = sim::test::CalibrationTestDrive().drive;
  const Eigen::Isometry3d T_vehicle_lidar_true = drive.lidars[0].T_vehicle_lidar;
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.linear() = YawPitch(0.5, 0.2);
  drive.lidars[0].T_vehicle_lidar = T_vehicle_lidar_true * E;  // what the data set would say

  ScanRegistrationOptions options;
  options.enabled = true;
  const ScanRegistrationReport report = RegisterScans(drive, 0, options);
  ASSERT_TRUE(report.applied) << report.message;
  EXPECT_GT(report.pairs_used, report.pairs / 2);
  // The error is found to a few hundredths of a degree (the drive is straight: the roll about the
  // direction of travel stays unknown, and it does not matter to the map).
  const Eigen::AngleAxisd left(report.R_lidar_correction.transpose() * E.linear());
  EXPECT_LT(left.angle() / kDegToRad, 0.05) << "heading " << report.heading_deg << " pitch "
                                            << report.pitch_deg;
  EXPECT_NEAR(report.heading_deg, 0.5, 0.05);
  EXPECT_NEAR(report.pitch_deg, 0.2, 0.05);
  // Scans two seconds apart lay 5 times further from each other's surface before than after.
  EXPECT_LT(report.spread_after_m * 5.0, report.spread_before_m)
      << report.spread_before_m << " -> " << report.spread_after_m;

  // The corrected trajectory puts the LiDAR where it was (to the precision of the estimate).
  const Drive corrected = WithCorrectedTrajectory(drive, report);
  const Drive& truth = sim::test::CalibrationTestDrive().drive;
  for (const double t : {truth.trajectory.StartTime(), truth.trajectory.EndTime()}) {
    const Eigen::Isometry3d T_true = truth.trajectory.T_world_vehicle(t) * T_vehicle_lidar_true;
    const Eigen::Isometry3d T_corrected =
        corrected.trajectory.T_world_vehicle(t) * corrected.lidars[0].T_vehicle_lidar;
    const Eigen::AngleAxisd difference(T_true.linear().transpose() * T_corrected.linear());
    EXPECT_LT(difference.angle() / kDegToRad, 0.05);
    EXPECT_LT((T_true.translation() - T_corrected.translation()).norm(), 0.01);
  }
}

TEST(ScanRegistration, LeavesACorrectOdometryAlone) {
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  ScanRegistrationOptions options;
  options.enabled = true;
  const ScanRegistrationReport report = RegisterScans(drive, 0, options);
  EXPECT_LT(report.correction_deg, 0.05);
  EXPECT_LT(report.spread_before_m, 0.02);
}

TEST(ScanRegistration, FindsTheMountingErrorThroughAnInsOdometrysWanderAndTraffic) {
  // The realistic drive: its odometry wanders by about a centimetre and 0.02 degree, cars move
  // through the scans. The mounting error is still found, and the map sharpened, measured as the
  // spread of scans two seconds apart, before and after.
  Drive drive = sim::test::RealisticTestDrive().drive;
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.linear() = YawPitch(0.5, 0.2);
  drive.lidars[0].T_vehicle_lidar = drive.lidars[0].T_vehicle_lidar * E;
  ScanRegistrationOptions options;
  options.enabled = true;
  const ScanRegistrationReport report = RegisterScans(drive, 0, options);
  ASSERT_TRUE(report.applied) << report.message;
  std::printf("heading %+.3f pitch %+.3f deg; spread %.4f -> %.4f m\n", report.heading_deg,
              report.pitch_deg, report.spread_before_m, report.spread_after_m);
  EXPECT_NEAR(report.heading_deg, 0.5, 0.1);
  EXPECT_NEAR(report.pitch_deg, 0.2, 0.1);
  EXPECT_LT(report.spread_after_m * 2.0, report.spread_before_m);
}

}  // namespace
}  // namespace roadcalib
