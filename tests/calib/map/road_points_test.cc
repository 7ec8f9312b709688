#include "calib/map/road_points.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "calib/io/kitti_raw.h"
#include "calib/map/local_map.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

RoadPoints RoadOf(const Drive& drive, const LocalMap& map) {
  return ExtractRoadPoints(map.points, drive.trajectory, drive.trajectory.StartTime(),
                           drive.trajectory.EndTime());
}

TEST(RoadPoints, SimulatedRoadIsTheAsphaltNotTheSidewalks) {
  // The simulator's road lies at z = 0; sidewalks stand 0.15 m above it behind a curb.
  const Drive& drive = sim::test::StraightTestDrive().drive;
  const LocalMap map = BuildLocalMap(drive, {drive.frames[5].timestamp_s}, LocalMapOptions{});
  const RoadPoints road = RoadOf(drive, map);
  ASSERT_FALSE(road.empty()) << road.message;
  EXPECT_GE(road.road_regions, 1);
  int on_road = 0, on_sidewalk = 0, map_on_road = 0;
  for (const std::uint32_t i : road.map_indices) {
    const float z = map.points.points_world[i].z();
    if (std::abs(z) < 0.05F) ++on_road;
    if (z > 0.1F && z < 0.2F) ++on_sidewalk;
  }
  for (const Eigen::Vector3f& p : map.points.points_world) {
    if (std::abs(p.z()) < 0.05F) ++map_on_road;
  }
  // Region growing crosses the 15 cm curb in places. Measured: 4 % of the road points lay on a
  // sidewalk before the map snapped flat neighbourhoods onto their planes, 23 % since (a smoother
  // curb for the normals). The camera's road mask keeps them out of the edge and NID costs; the
  // plane cost's voxels leave them out.
  EXPECT_GT(on_road, 0.7 * road.map_indices.size());
  EXPECT_LT(on_sidewalk, 0.3 * road.map_indices.size());
  EXPECT_GT(on_road, 0.6 * map_on_road);               // most of the asphalt
  // The plane cost's voxels are the driven surface only: no sidewalk, and a good part of the
  // road (measured: 44 % of the road voxels; the rest is sidewalk and road the path is far from).
  ASSERT_FALSE(road.voxels_world.empty());
  EXPECT_GT(road.off_surface_voxels, 0);
  int voxels_on_road = 0;
  for (const Eigen::Vector3f& p : road.voxels_world) {
    EXPECT_LT(p.z(), 0.08F);
    voxels_on_road += std::abs(p.z()) < 0.03F ? 1 : 0;
  }
  EXPECT_GT(voxels_on_road, 0.98 * road.voxels_world.size());
  EXPECT_GT(road.voxels_world.size(),
            0.3 * (road.voxels_world.size() + static_cast<std::size_t>(road.off_surface_voxels)));
}

TEST(RoadPoints, KittiRoadLiesUnderTheImu) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  const LocalMap map = BuildLocalMap(drive, {drive.frames[0].timestamp_s}, LocalMapOptions{});
  const RoadPoints road = RoadOf(drive, map);
  ASSERT_FALSE(road.empty()) << road.message;
  std::vector<float> z;
  for (const std::uint32_t i : road.map_indices) z.push_back(map.points.points_world[i].z());
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  EXPECT_NEAR(z[z.size() / 2], -0.93F, 0.1F);  // the OXTS unit is about 0.93 m above the road
  EXPECT_GT(road.map_indices.size(), map.points.size() / 5);
  // The driven-surface voxels lie on the road under the IMU too (measured: 41 % of the road
  // voxels; region growing also takes the sidewalks and the flat ground beside them).
  std::vector<float> surface_z;
  for (const Eigen::Vector3f& p : road.voxels_world) surface_z.push_back(p.z());
  ASSERT_GT(surface_z.size(), 0.3 * (surface_z.size() + road.off_surface_voxels));
  std::nth_element(surface_z.begin(), surface_z.begin() + surface_z.size() / 2, surface_z.end());
  EXPECT_NEAR(surface_z[surface_z.size() / 2], -0.93F, 0.1F);
}

TEST(RoadPoints, SubsetKeepsTheChosenDiscs) {
  PointMap map;
  for (int i = 0; i < 5; ++i) {
    map.Add(Eigen::Vector3f(i, 0, 0), Eigen::Vector3f::UnitZ(), 0.1F, 0.2F * i, 0);
  }
  const PointMap subset = SubsetOf(map, {1, 3});
  ASSERT_EQ(subset.size(), 2u);
  EXPECT_EQ(subset.points_world[1], Eigen::Vector3f(3, 0, 0));
  EXPECT_FLOAT_EQ(subset.intensity[0], 0.2F);
}

TEST(RoadPoints, AMapWithoutRoadSaysSo) {
  PointMap wall;  // a vertical wall beside the path, no ground
  for (int y = 0; y < 60; ++y) {
    for (int z = 0; z < 40; ++z) {
      wall.Add(Eigen::Vector3f(5.0F, 0.05F * y, 0.05F * z), Eigen::Vector3f::UnitX(), 0.04F, 0.5F, 0);
    }
  }
  const Trajectory path({0.0, 1.0}, {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()});
  const RoadPoints road = ExtractRoadPoints(wall, path, 0.0, 1.0);
  EXPECT_TRUE(road.empty());
  EXPECT_NE(road.message.find("no large, near-horizontal region"), std::string::npos) << road.message;
}

}  // namespace
}  // namespace roadcalib
