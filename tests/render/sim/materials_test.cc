// Materials: paint is brighter than asphalt to both sensors, by very different ratios (to the
// LiDAR only about twice, as on a KITTI road), and asphalt texture matters to the camera only.
#include "render/sim/materials.h"

#include <gtest/gtest.h>

#include <cmath>

namespace roadcalib::sim {
namespace {

struct Stats {
  double mean = 0.0;
  double stddev = 0.0;
};

template <typename F>
Stats Sample(Material m, F value) {
  double sum = 0.0;
  double sum2 = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    SurfacePoint s;
    s.material = m;
    s.p_world = Eigen::Vector3d(0.37 * i, 0.011 * i, 0.0);
    s.uv = Eigen::Vector2d(0.37 * i, -1.75 + 0.0005 * i);
    const double v = value(s);
    sum += v;
    sum2 += v * v;
  }
  return {sum / n, std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)))};
}

TEST(Materials, PaintIsAboutTwiceAsBrightAsAsphaltToTheLidar) {
  const Stats paint = Sample(Material::kPaint, LidarReflectivity);
  const Stats asphalt = Sample(Material::kAsphalt, LidarReflectivity);
  EXPECT_GT(paint.mean, 1.6 * asphalt.mean);
  EXPECT_LT(paint.mean, 2.6 * asphalt.mean);
  EXPECT_GT(asphalt.mean, 0.2);
  EXPECT_GT(paint.mean - 2 * paint.stddev, asphalt.mean + 2 * asphalt.stddev);
}

TEST(Materials, CameraAndLidarContrastsDiffer) {
  const Stats paint_cam = Sample(Material::kPaint, CameraAlbedo);
  const Stats asphalt_cam = Sample(Material::kAsphalt, CameraAlbedo);
  const Stats paint_lidar = Sample(Material::kPaint, LidarReflectivity);
  const Stats asphalt_lidar = Sample(Material::kAsphalt, LidarReflectivity);
  EXPECT_GT(paint_cam.mean, 2.5 * asphalt_cam.mean);
  const double camera_ratio = paint_cam.mean / asphalt_cam.mean;
  const double lidar_ratio = paint_lidar.mean / asphalt_lidar.mean;
  EXPECT_LT(lidar_ratio, 0.6 * camera_ratio);
  // Asphalt texture: visible to the camera (relative spread), nearly flat to the LiDAR.
  EXPECT_GT(asphalt_cam.stddev / asphalt_cam.mean, 3.0 * asphalt_lidar.stddev / asphalt_lidar.mean);
  // Foliage is dark to the camera and bright in the near infrared.
  EXPECT_LT(Sample(Material::kFoliage, CameraAlbedo).mean, 0.3);
  EXPECT_GT(Sample(Material::kFoliage, LidarReflectivity).mean, 0.5);
}

TEST(Materials, RoadAndPaintClasses) {
  EXPECT_TRUE(IsRoad(Material::kAsphalt));
  EXPECT_TRUE(IsRoad(Material::kPaint));
  EXPECT_FALSE(IsRoad(Material::kSidewalk));
  EXPECT_FALSE(IsRoad(Material::kCurb));
  EXPECT_TRUE(IsPaint(Material::kPaint));
  EXPECT_FALSE(IsPaint(Material::kAsphalt));
}

}  // namespace
}  // namespace roadcalib::sim
