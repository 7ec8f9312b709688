#include "calib/io/kitti_odometry.h"

#include <gtest/gtest.h>

#include "calib/io/input_error.h"
#include "calib/io/kitti_raw.h"
#include "tests/calib/io/drive_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

TEST(KittiOdometry, FixtureLoadsToTheSameTransformsAsItsRawDrive) {
  const auto sequence = test::MakeKittiOdometryFixture("odometry_same_transforms", "0002", 4);
  for (int camera : {0, 1}) {
    DriveLoadOptions options;
    options.camera = camera;
    const Drive odometry = LoadKittiOdometrySequence(sequence, options);
    const Drive raw = LoadKittiRawDrive(test::KittiRawDrive("0002"), options);
    EXPECT_EQ(odometry.format, DriveFormat::kKittiOdometry);
    ASSERT_EQ(odometry.frames.size(), 4u);
    EXPECT_EQ(odometry.scans.size(), 4u);
    EXPECT_EQ(odometry.camera_name, raw.camera_name);
    EXPECT_TRUE(odometry.stereo.camera.K().isApprox(raw.stereo.camera.K(), 1e-12));
    EXPECT_EQ(odometry.stereo.camera.width, raw.stereo.camera.width);
    EXPECT_EQ(odometry.stereo.camera.height, raw.stereo.camera.height);
    EXPECT_NEAR(odometry.stereo.partner_x_m, raw.stereo.partner_x_m, 1e-9);

    // Camera to LiDAR: the published calibration, whatever each format calls its vehicle.
    EXPECT_TRUE(test::PosesNear(raw.T_cam_lidar(0, *raw.ground_truth_T_cam_vehicle),
                                odometry.T_cam_lidar(0, *odometry.ground_truth_T_cam_vehicle),
                                1e-7, 1e-9))  // the fixture prints 12 digits
        << "camera " << camera;

    // The LiDAR's motion between frames agrees: T_lidar0_lidar(t) from both trajectories.
    const auto lidar_motion = [](const Drive& drive, std::size_t i) {
      const Eigen::Isometry3d T_vehicle_lidar = drive.lidars[0].T_vehicle_lidar;
      const Eigen::Isometry3d T_world_lidar0 =
          drive.trajectory.T_world_vehicle(drive.frames[0].timestamp_s) * T_vehicle_lidar;
      return T_world_lidar0.inverse() *
             drive.trajectory.T_world_vehicle(drive.frames[i].timestamp_s) * T_vehicle_lidar;
    };
    for (std::size_t i = 1; i < 4; ++i) {
      EXPECT_TRUE(test::PosesNear(lidar_motion(raw, i), lidar_motion(odometry, i), 1e-6, 1e-8));
      EXPECT_NEAR(odometry.frames[i].timestamp_s - odometry.frames[0].timestamp_s,
                  raw.frames[i].timestamp_s - raw.frames[0].timestamp_s, 1e-9);
    }
    // Scans are the same files' points.
    EXPECT_EQ(odometry.LoadScan(odometry.scans[2]).size(), raw.LoadScan(raw.scans[2]).size());
  }
}

TEST(KittiOdometry, PosesFileCanBeGivenExplicitly) {
  const auto sequence = test::MakeKittiOdometryFixture("odometry_explicit_poses", "0002", 2);
  const auto root = sequence.parent_path().parent_path();
  std::filesystem::rename(root / "poses", root / "elsewhere");
  EXPECT_THROW(LoadKittiOdometrySequence(sequence, DriveLoadOptions{}), InputError);
  DriveLoadOptions options;
  options.poses_file = root / "elsewhere" / "00.txt";
  const Drive drive = LoadKittiOdometrySequence(sequence, options);
  EXPECT_EQ(drive.frames.size(), 2u);
  EXPECT_EQ(drive.trajectory_file, options.poses_file);
}

TEST(KittiOdometry, MissingPosesSayWhereTheyWereLookedFor) {
  const auto sequence = test::MakeKittiOdometryFixture("odometry_missing_poses", "0002", 2);
  std::filesystem::remove_all(sequence.parent_path().parent_path() / "poses");
  try {
    LoadKittiOdometrySequence(sequence, DriveLoadOptions{});
    FAIL() << "no exception";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("poses/00.txt"), std::string::npos) << message;
    EXPECT_NE(message.find("--poses"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace roadcalib
