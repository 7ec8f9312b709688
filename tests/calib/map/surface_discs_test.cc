#include "calib/map/surface_discs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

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
  SurfaceDiscOptions options;
  options.snap_to_plane = false;
  EstimateSurfaceDiscs(options, &points, &normals, &radii);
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
  EstimateSurfaceDiscs(options, &points, &normals, &radii);
  EXPECT_EQ(normals[0], Eigen::Vector3f::UnitZ());
  EXPECT_FLOAT_EQ(radii[1], static_cast<float>(options.max_radius_m));
}

// A road patch with a 15 cm curb along y = 2: points scattered 1 cm about their surface.
struct NoisyCurbedRoad {
  NoisyCurbedRoad() {
    std::normal_distribution<float> noise(0.0F, 0.01F);
    for (int i = 0; i < 160; ++i) {
      for (int j = 0; j < 120; ++j) {
        const float x = 0.025F * i;
        const float y = 0.025F * j;
        const float z = y >= 2.0F ? 0.15F : 0.0F;
        true_z.push_back(z);
        noisy.emplace_back(x, y, z + noise(test::Random()));
      }
    }
  }
  // The points after EstimateSurfaceDiscs with `options`.
  std::vector<Eigen::Vector3f> Estimated(const SurfaceDiscOptions& options) const {
    std::vector<Eigen::Vector3f> points = noisy;
    std::vector<Eigen::Vector3f> normals;
    std::vector<float> radii;
    EstimateSurfaceDiscs(options, &points, &normals, &radii);
    return points;
  }
  std::vector<float> true_z;
  std::vector<Eigen::Vector3f> noisy;
};

TEST(SurfaceDiscs, SnappingRemovesNoiseOnFlatRoadAndKeepsTheCurb) {
  const NoisyCurbedRoad road;
  const SurfaceDiscOptions options;
  ASSERT_TRUE(options.snap_to_plane);
  const std::vector<Eigen::Vector3f> points = road.Estimated(options);
  double flat_before = 0.0, flat_after = 0.0;
  int flat = 0, curb_kept = 0, curb = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Horizontal positions never move on a horizontal plane's normal.
    EXPECT_NEAR(points[i].x(), road.noisy[i].x(), 2e-3F);
    const float y = road.noisy[i].y();
    const float z = road.true_z[i];
    if (y < 1.2F || y > 2.8F) {  // neighbourhoods away from the curb
      flat_before += std::pow(road.noisy[i].z() - z, 2.0);
      flat_after += std::pow(points[i].z() - z, 2.0);
      ++flat;
    } else if (std::abs(y - 2.0F) < 0.05F) {  // the curb's edge: nothing flattened across it
      ++curb;
      if (std::abs(points[i].z() - z) < 0.04F) ++curb_kept;
    }
  }
  EXPECT_LT(std::sqrt(flat_after / flat), 0.25 * std::sqrt(flat_before / flat));
  EXPECT_EQ(curb_kept, curb);
}

TEST(SurfaceDiscs, SnappingOffLeavesPointsWhereTheyWere) {
  const NoisyCurbedRoad road;
  SurfaceDiscOptions options;
  options.snap_to_plane = false;
  EXPECT_EQ(road.Estimated(options), road.noisy);
}

// Flat road scattered 1 cm about its surface, with 3 mm slabs of paint (intensity 0.9, asphalt
// 0.1): 20 cm stripes every 60 cm across x.
struct PaintedRoad {
  static constexpr float kPaintM = 0.003F;
  PaintedRoad() {
    std::normal_distribution<float> noise(0.0F, 0.01F);
    for (int i = 0; i < 240; ++i) {
      for (int j = 0; j < 120; ++j) {
        const float x = 0.025F * i;
        const bool paint = std::fmod(x, 0.6F) < 0.2F;
        points.emplace_back(x, 0.025F * j, (paint ? kPaintM : 0.0F) + noise(test::Random()));
        intensities.push_back(paint ? 0.9F : 0.1F);
      }
    }
  }
  // Mean of `values` over the paint less that over the asphalt.
  double PaintLessAsphalt(const std::vector<float>& values) const {
    double paint = 0.0, asphalt = 0.0;
    int paint_count = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const bool is_paint = intensities[i] > 0.5F;
      (is_paint ? paint : asphalt) += values[i];
      paint_count += is_paint ? 1 : 0;
    }
    return paint / paint_count - asphalt / static_cast<double>(values.size() - paint_count);
  }
  // Mean height of the paint less that of the asphalt after EstimateSurfaceDiscs, and the
  // relief it reports per point.
  double Relief(const SurfaceDiscOptions& options, bool with_intensities, SurfaceDiscStats* stats,
                std::vector<float>* relief_m) const {
    std::vector<Eigen::Vector3f> snapped = points;
    std::vector<Eigen::Vector3f> normals;
    std::vector<float> radii;
    *stats = EstimateSurfaceDiscs(options, &snapped, &normals, &radii,
                                  with_intensities ? &intensities : nullptr, relief_m);
    std::vector<float> heights(snapped.size());
    for (std::size_t i = 0; i < snapped.size(); ++i) heights[i] = snapped[i].z();
    return PaintLessAsphalt(heights);
  }
  std::vector<Eigen::Vector3f> points;
  std::vector<float> intensities;
};

TEST(SurfaceDiscs, SnappingKeepsTheMarkingsReliefThatTheirIntensityExplains) {
  // Snapped without intensities, the 3 mm slabs flatten into the asphalt; with them, the fitted
  // slope (metres per unit of intensity) keeps them 3 mm proud while the noise goes.
  const PaintedRoad road;
  SurfaceDiscOptions options;
  options.keep_marking_relief = true;
  SurfaceDiscStats stats;
  std::vector<float> relief_m = {1.0F};
  EXPECT_LT(std::abs(road.Relief(options, false, &stats, &relief_m)), 0.001);
  EXPECT_EQ(stats.relief_m_per_intensity, 0.0);
  EXPECT_TRUE(relief_m.empty());  // nothing kept, nothing for the renderer to allow for
  EXPECT_GT(stats.snapped, road.points.size() * 9 / 10);
  EXPECT_NEAR(road.Relief(options, true, &stats, &relief_m), PaintedRoad::kPaintM, 0.0005);
  EXPECT_NEAR(stats.relief_m_per_intensity, PaintedRoad::kPaintM / 0.8, 0.0006);
  // Each point's reported relief is what it was left standing above its neighbourhood's plane.
  ASSERT_EQ(relief_m.size(), road.points.size());
  EXPECT_NEAR(road.PaintLessAsphalt(relief_m), PaintedRoad::kPaintM, 0.0005);
  SurfaceDiscOptions flatten = options;
  flatten.keep_marking_relief = false;
  EXPECT_LT(std::abs(road.Relief(flatten, true, &stats, &relief_m)), 0.001);
  EXPECT_TRUE(relief_m.empty());
}

TEST(SurfaceDiscs, IntensitiesMustMatchThePoints) {
  std::vector<Eigen::Vector3f> points = {{0, 0, 0}, {1, 0, 0}};
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> radii;
  const std::vector<float> one = {0.5F};
  EXPECT_THROW(EstimateSurfaceDiscs(SurfaceDiscOptions{}, &points, &normals, &radii, &one),
               std::invalid_argument);
}

}  // namespace
}  // namespace roadcalib
