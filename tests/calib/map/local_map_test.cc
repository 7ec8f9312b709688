#include "calib/map/local_map.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "calib/io/kitti_raw.h"
#include "calib/io/native_drive.h"
#include "render/geometry/rigid_transform.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

std::vector<double> FrameTimes(const Drive& drive, std::initializer_list<std::size_t> frames) {
  std::vector<double> times;
  for (std::size_t f : frames) times.push_back(drive.frames.at(f).timestamp_s);
  return times;
}

TEST(LocalMap, KittiRoadLiesUnderTheImuAndHasVerticalNormals) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  const LocalMap map = BuildLocalMap(drive, FrameTimes(drive, {0}), LocalMapOptions{});
  EXPECT_EQ(map.scans_used, 10u);
  ASSERT_TRUE(map.points.Problem().empty()) << map.points.Problem();
  // Road points: within 4 m of the vehicle's path in the first 8 m, below the IMU. The OXTS unit
  // sits about 0.93 m above the road in KITTI's rig (velodyne 1.73 m, IMU 0.80 m below it).
  std::vector<float> road_z;
  int vertical = 0;
  for (std::size_t i = 0; i < map.points.size(); ++i) {
    const Eigen::Vector3f& p = map.points.points_world[i];
    if (p.x() < 2.0F || p.x() > 8.0F || std::abs(p.y()) > 4.0F || p.z() > -0.5F) continue;
    road_z.push_back(p.z());
    if (std::abs(map.points.normals_world[i].z()) > 0.95F) ++vertical;
  }
  ASSERT_GT(road_z.size(), 5000u);
  std::nth_element(road_z.begin(), road_z.begin() + road_z.size() / 2, road_z.end());
  EXPECT_NEAR(road_z[road_z.size() / 2], -0.93F, 0.08F);
  EXPECT_GT(vertical, 0.9 * road_z.size());
  // Intensities are normalised to 0..1.
  EXPECT_EQ(*std::max_element(map.points.intensity.begin(), map.points.intensity.end()), 1.0F);
  EXPECT_EQ(*std::min_element(map.points.intensity.begin(), map.points.intensity.end()), 0.0F);
}

TEST(LocalMap, WindowSelectsScansByDistanceAroundTheImages) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0009"), DriveLoadOptions{});
  LocalMapOptions options;
  options.window_behind_m = 0.0;
  options.window_ahead_m = 5.0;
  const LocalMap map = BuildLocalMap(drive, FrameTimes(drive, {10}), options);
  const double s10 = drive.trajectory.DistanceAtM(drive.frames[10].timestamp_s);
  std::size_t expected = 0;
  for (const ScanRecord& scan : drive.scans) {
    const double s = drive.trajectory.DistanceAtM(scan.timestamp_s);
    if (s >= s10 && s <= s10 + 5.0) ++expected;
  }
  EXPECT_GT(expected, 2u);
  EXPECT_LT(expected, drive.scans.size() / 2);
  EXPECT_EQ(map.scans_used, expected);
  EXPECT_NEAR(map.window_end_m - map.window_start_m, 5.0, 1e-9);
  // Two images: the union of both windows.
  const LocalMap two = BuildLocalMap(drive, FrameTimes(drive, {10, 40}), options);
  EXPECT_GT(two.scans_used, map.scans_used);
}

TEST(LocalMap, VoxelDownsamplingKeepsOnePointPerVoxel) {
  DriveLoadOptions load;
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), load);
  LocalMapOptions options;
  const LocalMap full = BuildLocalMap(drive, FrameTimes(drive, {0}), options);
  options.voxel_m = 0.1;
  const LocalMap thin = BuildLocalMap(drive, FrameTimes(drive, {0}), options);
  EXPECT_LT(thin.points.size(), full.points.size() / 2);
  EXPECT_EQ(thin.points_read, full.points_read);
  // Deterministic despite the parallel accumulation.
  const LocalMap again = BuildLocalMap(drive, FrameTimes(drive, {0}), options);
  EXPECT_EQ(again.points.points_world, thin.points.points_world);
}

// A drive moving at 10 m/s along x whose LiDAR sees one fixed world point at 100 instants of a
// scan: de-skewed, all its returns land on that point.
TEST(LocalMap, DeskewingUsesEachPointsOwnTime) {
  Drive description;
  description.name = "deskew";
  description.camera_name = "cam";
  description.partner_name = "cam_right";
  description.stereo.camera = PinholeCamera{64, 48, 50, 50, 31.5, 23.5};
  description.stereo.partner_x_m = 0.5;
  description.lidars = {{"lidar", Eigen::Isometry3d::Identity()}};
  const auto folder = test::ScratchDir("local_map_deskew") / "drive";
  NativeDriveWriter writer(folder, description);
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i <= 100; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().x() = 0.1 * i;  // 10 m/s at 100 Hz
    times.push_back(0.01 * i);
    poses.push_back(T);
  }
  const Trajectory trajectory(times, poses);
  writer.SetTrajectory(trajectory);
  const Eigen::Vector3d p_world(20.0, 5.0, 0.0);
  LidarScan scan;
  for (int k = 0; k < 100; ++k) {
    const double dt = 0.001 * k;
    scan.points_lidar.push_back((trajectory.T_world_vehicle(0.3 + dt).inverse() * p_world).cast<float>());
    scan.intensity.push_back(1.0F);
    scan.time_offset_s.push_back(static_cast<float>(dt));
  }
  writer.AddScan(0, 0.3, scan);
  writer.AddFrame(0, 0.3, cv::Mat(48, 64, CV_8U, cv::Scalar(0)), cv::Mat(48, 64, CV_8U, cv::Scalar(0)));
  const Drive drive = LoadNativeDrive(writer.Finish(), DriveLoadOptions{});

  LocalMapOptions options;
  const LocalMap deskewed = BuildLocalMap(drive, {0.3}, options);
  ASSERT_EQ(deskewed.points.size(), 100u);
  for (const Eigen::Vector3f& p : deskewed.points.points_world) {
    EXPECT_LT((p.cast<double>() - p_world).norm(), 0.003);  // the 0.5 ms pose grid: 2.5 mm
  }
  options.deskew = false;
  const LocalMap skewed = BuildLocalMap(drive, {0.3}, options);
  double worst = 0.0;
  for (const Eigen::Vector3f& p : skewed.points.points_world) {
    worst = std::max(worst, (p.cast<double>() - p_world).norm());
  }
  EXPECT_NEAR(worst, 0.99, 0.01);  // 99 ms at 10 m/s
}


// Drive 0013 (scans cropped to the rear half): a car follows in the ego lane, and its points,
// accumulated over the sweeps, hover above the road ahead of every later camera position. At
// frame 71 the lane 5-25 m ahead of the vehicle, 0.5-1.8 m above the road, holds that trail;
// removed, what is left there is a few percent of it, and the road under it stays.
TEST(LocalMap, TheFollowingCarsTrailOnDrive0013IsRemovedAndTheRoadStays) {
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0013"), load);
  const double t = drive.frames.at(71).timestamp_s;
  const Eigen::Isometry3d T_vehicle_world = drive.trajectory.T_world_vehicle(t).inverse();
  // The OXTS unit (KITTI's vehicle frame) sits about 0.93 m above the road.
  const auto count = [&](const LocalMap& map, double low_m, double high_m) {
    std::size_t n = 0;
    for (const Eigen::Vector3f& p : map.points.points_world) {
      const Eigen::Vector3d q = T_vehicle_world * p.cast<double>();
      const double height = q.z() + 0.93;
      if (q.x() > 5.0 && q.x() < 25.0 && std::abs(q.y()) < 1.5 && height > low_m && height < high_m) ++n;
    }
    return n;
  };
  LocalMapOptions options;
  options.free_space.enabled = false;
  const LocalMap kept = BuildLocalMap(drive, {t}, options);
  options.free_space.enabled = true;
  const LocalMap removed = BuildLocalMap(drive, {t}, options);
  const std::size_t trail_before = count(kept, 0.5, 1.8);
  const std::size_t trail_after = count(removed, 0.5, 1.8);
  ASSERT_GT(trail_before, 2000u);
  EXPECT_LT(trail_after, trail_before / 10) << trail_after << " of " << trail_before;
  const std::size_t road_before = count(kept, -0.3, 0.2);
  const std::size_t road_after = count(removed, -0.3, 0.2);
  EXPECT_GT(road_after, road_before * 9 / 10) << road_after << " of " << road_before;
  EXPECT_EQ(removed.free_space.points_removed, kept.points.size() - removed.points.size());
}

TEST(LocalMap, BothLanesOfDrive0013AreFreeOfTrafficAfterFiltering) {
  // Frame 58: a car follows in the lane, oncoming cars pass in the other. Traffic left in the map
  // stands above the lanes as dark discs that hide the road from the camera. The lanes: from
  // 2 m right of the path to 4.5 m left of it (the dashed centre line is about 1.7 m left).
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0013"), load);
  const double t = drive.frames.at(58).timestamp_s;
  const Eigen::Isometry3d T_vehicle_world = drive.trajectory.T_world_vehicle(t).inverse();
  // The road climbs: a point's height is taken above the road under the pose nearest to it.
  std::vector<Eigen::Isometry3d> T_vehicle_world_along;
  for (const StereoFrame& frame : drive.frames) {
    T_vehicle_world_along.push_back(drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse());
  }
  const auto raised = [&](const LocalMap& map) {
    std::size_t n = 0;
    for (const Eigen::Vector3f& p : map.points.points_world) {
      const Eigen::Vector3d q = T_vehicle_world * p.cast<double>();
      if (!(q.x() > 4.0 && q.x() < 25.0 && q.y() > -2.0 && q.y() < 4.5)) continue;
      const auto nearest = std::min_element(
          T_vehicle_world_along.begin(), T_vehicle_world_along.end(),
          [&](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
            return std::abs((a * p.cast<double>()).x()) < std::abs((b * p.cast<double>()).x());
          });
      const double height = (*nearest * p.cast<double>()).z() + 0.93;  // OXTS 0.93 m up
      if (height > 0.3 && height < 2.0) ++n;
    }
    return n;
  };
  LocalMapOptions options;
  options.free_space.enabled = false;
  const std::size_t before = raised(BuildLocalMap(drive, {t}, options));
  options.free_space.enabled = true;
  const std::size_t after = raised(BuildLocalMap(drive, {t}, options));
  ASSERT_GT(before, 5000u);
  EXPECT_LT(after, before / 50) << after << " of " << before << " raised points kept";
}

}  // namespace
}  // namespace roadcalib
