// The geometry cost and its two sides: the stereo pair's points, and the map's discs to measure
// their distance to.
#include "calib/cost/geometry_alignment_cost.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calib/stereo/disparity.h"
#include "calib/stereo/stereo_points.h"

namespace roadcalib {
namespace {

constexpr double kCameraHeight = 1.6;
constexpr double kWallX = 3.0;  // a wall 3 m to the right of the camera, along its path

StereoRig TestRig() {
  StereoRig rig;
  rig.camera = PinholeCamera{640, 240, 500.0, 500.0, 320.0, 100.0};
  rig.partner_x_m = 0.5;
  return rig;
}

RoadPlane FlatRoad() {  // camera frame: y down, the road kCameraHeight below
  RoadPlane plane;
  plane.found = true;
  plane.normal = Eigen::Vector3d(0.0, -1.0, 0.0);
  plane.distance_m = kCameraHeight;
  return plane;
}

// The disparity of a flat road with a 3 m high wall standing on it at x = kWallX.
cv::Mat RoadAndWallDisparity(const StereoRig& rig) {
  const PinholeCamera& c = rig.camera;
  cv::Mat disparity(c.height, c.width, CV_32F, cv::Scalar(kInvalidDisparity));
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d ray((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      double z = 1e9;
      if (ray.y() > 1e-6) z = kCameraHeight / ray.y();  // the road
      if (ray.x() > 1e-6) {
        const double wall_z = kWallX / ray.x();
        const double wall_height = kCameraHeight - ray.y() * wall_z;
        if (wall_z < z && wall_height > 0.0 && wall_height < 3.0) z = wall_z;
      }
      if (z < 100.0) disparity.at<float>(v, u) = static_cast<float>(rig.DisparityFromDepth(z));
    }
  }
  return disparity;
}

TEST(StereoPoints, TriangulatesTheRoadAndTheWallWithinTheWindow) {
  const StereoRig rig = TestRig();
  StereoPointOptions options;
  options.voxel_m = 0.0;  // every grid pixel's point, exactly where it is
  const std::vector<Eigen::Vector3f> points =
      TriangulateStereoPoints(RoadAndWallDisparity(rig), rig, FlatRoad(), options);
  ASSERT_GT(points.size(), 1000u);
  std::size_t road = 0, wall = 0;
  for (const Eigen::Vector3f& p : points) {
    const double height = kCameraHeight - p.y();
    const bool on_road = std::abs(height) < 1e-3;
    const bool on_wall = std::abs(p.x() - kWallX) < 1e-3;
    EXPECT_TRUE(on_road || on_wall) << p.transpose();
    road += on_road;
    wall += on_wall;
    EXPECT_LE(height, options.max_height_m + 1e-3);  // the wall's top stays out
    EXPECT_GE(p.z(), options.min_depth_m - 1e-3);
    EXPECT_LE(p.z(), options.max_depth_m + 1e-3);
  }
  EXPECT_GT(road, 500u);
  EXPECT_GT(wall, 100u);
  // Without a road plane the height is unknown and the wall's top is kept.
  RoadPlane none;
  const auto all = TriangulateStereoPoints(RoadAndWallDisparity(rig), rig, none, options);
  EXPECT_GT(all.size(), points.size());
  // One mean per 10 cm voxel: far fewer points, each still on the road or the wall, or at the
  // wall's foot between the two.
  options.voxel_m = 0.1;
  const auto means = TriangulateStereoPoints(RoadAndWallDisparity(rig), rig, FlatRoad(), options);
  EXPECT_LT(means.size(), points.size() * 7 / 10);
  EXPECT_GT(means.size(), 300u);
  for (const Eigen::Vector3f& p : means) {
    const double height = kCameraHeight - p.y();
    EXPECT_TRUE(std::abs(height) < 1e-3 || std::abs(p.x() - kWallX) < 1e-3 ||
                (height < 0.1 && p.x() > kWallX - 0.1 && p.x() < kWallX))
        << p.transpose();
  }
}

TEST(DiscIndex, MeasuresToTheDiscsSurfaceAndCapsTheDistance) {
  PointMap map;  // a floor of discs 10 cm apart, radius 6 cm, normals up
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      map.points_world.emplace_back(0.1F * i, 0.1F * j, 0.0F);
      map.normals_world.emplace_back(0.0F, 0.0F, 1.0F);
      map.radius_m.push_back(0.06F);
    }
  }
  const DiscIndex index(map, DiscIndexOptions{});
  EXPECT_EQ(index.size(), 400u);
  // Above the floor between two centres: the height, not the distance to a centre.
  EXPECT_NEAR(index.NearestDistance({1.04F, 1.0F, 0.03F}, 1.0), 0.03, 1e-4);
  // Beside the floor's edge: beyond the last disc's rim (and its voxel's half width).
  EXPECT_NEAR(index.NearestDistance({2.4F, 1.0F, 0.0F}, 1.0), 2.4 - 1.9 - 0.06 - 0.025, 1e-4);
  EXPECT_DOUBLE_EQ(index.NearestDistance({1.0F, 1.0F, 5.0F}, 0.3), 0.3);
}

TEST(GeometryAlignmentCost, IsZeroOnTheMapAndGrowsAsTheCameraMovesAcross) {
  const StereoRig rig = TestRig();
  CostImage image;
  image.stereo_points_cam = TriangulateStereoPoints(RoadAndWallDisparity(rig), rig, FlatRoad(), {});
  ASSERT_FALSE(image.stereo_points_cam.empty());
  // The map: the same road and wall, densely sampled points (no normals); the world is the
  // camera frame at the truth.
  PointMap map;
  for (double z = 0.0; z < 30.0; z += 0.02) {
    for (double h = 0.0; h < 3.0; h += 0.02) {
      map.points_world.emplace_back(static_cast<float>(kWallX), static_cast<float>(kCameraHeight - h),
                                    static_cast<float>(z));
    }
    for (double x = -20.0; x < kWallX; x += 0.02) {
      map.points_world.emplace_back(static_cast<float>(x), static_cast<float>(kCameraHeight),
                                    static_cast<float>(z));
    }
  }
  const DiscIndex index(map, DiscIndexOptions{});
  const GeometryAlignmentCost cost(index, GeometryAlignmentOptions{});
  CostLevelImage level;
  level.source = &image;
  const RenderedView view;
  const auto at = [&](const Eigen::Vector3d& camera_moved_by) {
    Eigen::Isometry3d T_cam_world = Eigen::Isometry3d::Identity();
    T_cam_world.translation() = -camera_moved_by;
    return *cost.Evaluate(CostInput{level, view, view.intensity, Eigen::Isometry3d::Identity(), T_cam_world});
  };
  const double truth = at(Eigen::Vector3d::Zero());
  EXPECT_LT(truth, 0.03);  // the voxel means at the wall's foot lie between road and wall
  // Across the road only the wall says where the camera is; in height the whole road does.
  EXPECT_GT(at({0.05, 0.0, 0.0}), truth + 0.005);
  EXPECT_GT(at({-0.05, 0.0, 0.0}), truth + 0.005);
  EXPECT_GT(at({0.1, 0.0, 0.0}), at({0.05, 0.0, 0.0}));
  EXPECT_GT(at({0.0, 0.05, 0.0}), truth + 0.05);
  EXPECT_NEAR(at({1.0, 1.0, 0.0}), 1.0, 1e-9);  // every point beyond the truncation
  // An image without points has no value, and counts as the worst.
  CostImage bare;
  CostLevelImage bare_level;
  bare_level.source = &bare;
  EXPECT_FALSE(cost.Evaluate(CostInput{bare_level, view, view.intensity, Eigen::Isometry3d::Identity(),
                                       Eigen::Isometry3d::Identity()}));
  EXPECT_DOUBLE_EQ(cost.WorstValue(bare_level), 1.0);
}

}  // namespace
}  // namespace roadcalib
