#include "calib/map/surface_discs.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/test_support.h"

namespace roadcalib {
namespace {

TEST(SurfaceDiscs, PlaneGetsItsNormalAndARadiusFromItsSpacing) {
  // A tilted plane sampled on a 5 cm grid, with 1 mm noise.
  const Eigen::Vector3f normal = Eigen::Vector3f(0.1F, -0.2F, 1.0F).normalized();
  const Eigen::Vector3f a = normal.cross(Eigen::Vector3f::UnitX()).normalized();
  const Eigen::Vector3f b = normal.cross(a);
  std::normal_distribution<float> noise(0.0F, 0.001F);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) {
      points.push_back(Eigen::Vector3f(3, 4, 1) + 0.05F * (i * a + j * b) +
                       noise(test::Random()) * normal);
    }
  }
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> radii;
  const SurfaceDiscOptions options;
  EstimateSurfaceDiscs(points, options, &normals, &radii);
  ASSERT_EQ(normals.size(), points.size());
  int aligned = 0;
  double radius_sum = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(normals[i].norm(), 1.0F, 1e-5F);
    if (std::abs(normals[i].dot(normal)) > std::cos(2.0 * M_PI / 180.0)) ++aligned;
    radius_sum += radii[i];
  }
  EXPECT_GT(aligned, 0.99 * points.size());
  // Interior cells see the true density: radius = 0.75 * 5 cm; border cells see less area.
  EXPECT_NEAR(radius_sum / points.size(), options.radius_factor * 0.05, 0.01);
}

TEST(SurfaceDiscs, IsolatedPointsGetTheFallback) {
  std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {10, 10, 10}};
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> radii;
  SurfaceDiscOptions options;
  EstimateSurfaceDiscs(points, options, &normals, &radii);
  EXPECT_EQ(normals[0], Eigen::Vector3f::UnitZ());
  EXPECT_FLOAT_EQ(radii[1], static_cast<float>(options.max_radius_m));
}

}  // namespace
}  // namespace roadcalib
