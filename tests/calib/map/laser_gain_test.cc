#include "calib/map/laser_gain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/test_support.h"

namespace roadcalib {
namespace {

float Median(std::vector<float> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// A road along x with a marking stripe at y = 1.5, scanned by 16 lasers, each with its own gain
// (and a small offset): after normalisation every laser's asphalt reads alike and the stripe
// stays bright.
TEST(LaserGain, RemovesAPerLaserGainPatternAndKeepsTheMarking) {
  std::mt19937& random = test::Random();
  std::normal_distribution<float> texture(0.0F, 0.03F);
  std::uniform_real_distribution<float> along(0.0F, 40.0F);
  std::uniform_real_distribution<float> across(-4.0F, 4.0F);
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint8_t> lidar;
  std::vector<std::uint16_t> laser;
  std::vector<float> intensity;
  std::vector<bool> stripe;
  for (std::uint16_t l = 0; l < 16; ++l) {
    const float gain = 0.75F + 0.08F * static_cast<float>(l % 7);
    const float offset = 0.02F * static_cast<float>(l % 5);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3f p(along(random), across(random), 0.0F);
      const bool on_stripe = std::abs(p.y() - 1.5F) < 0.1F;
      const float reflectivity = (on_stripe ? 0.8F : 0.2F) + texture(random);
      points.push_back(p);
      lidar.push_back(0);
      laser.push_back(static_cast<std::uint16_t>(100 + l * 7));
      intensity.push_back(gain * reflectivity + offset);
      stripe.push_back(on_stripe);
    }
  }
  std::vector<Eigen::Vector3f> path;
  for (float x = 0.0F; x <= 40.0F; x += 1.0F) path.emplace_back(x, 0.0F, 1.0F);

  const auto asphalt_medians = [&](const std::vector<float>& values) {
    std::vector<float> medians;
    for (std::uint16_t l = 0; l < 16; ++l) {
      std::vector<float> own;
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (laser[i] == 100 + l * 7 && !stripe[i]) own.push_back(values[i]);
      }
      medians.push_back(Median(own));
    }
    return medians;
  };
  const std::vector<float> before = asphalt_medians(intensity);
  ASSERT_GT(*std::max_element(before.begin(), before.end()) -
                *std::min_element(before.begin(), before.end()),
            0.1F);

  const LaserGainStats stats =
      NormaliseLaserGains(LaserGainOptions{}, points, lidar, laser, path, &intensity);
  EXPECT_EQ(stats.lasers, 16u);
  EXPECT_EQ(stats.normalised, 16u);
  const std::vector<float> after = asphalt_medians(intensity);
  EXPECT_LT(*std::max_element(after.begin(), after.end()) -
                *std::min_element(after.begin(), after.end()),
            0.01F);
  // The stripe's points, every laser's, stay brighter than any laser's asphalt.
  float dimmest_stripe = 1e9F;
  for (std::size_t i = 0; i < intensity.size(); ++i) {
    if (stripe[i]) dimmest_stripe = std::min(dimmest_stripe, intensity[i]);
  }
  EXPECT_GT(dimmest_stripe, *std::max_element(after.begin(), after.end()) + 0.1F);
}

TEST(LaserGain, LeavesLasersWithoutIdsOrFarFromThePathAlone) {
  std::vector<Eigen::Vector3f> points(500, Eigen::Vector3f(100.0F, 0.0F, 0.0F));
  std::vector<std::uint8_t> lidar(500, 0);
  std::vector<std::uint16_t> laser(500, 3);
  std::vector<float> intensity(500, 0.7F);
  const std::vector<Eigen::Vector3f> path = {Eigen::Vector3f::Zero()};
  EXPECT_EQ(NormaliseLaserGains(LaserGainOptions{}, points, lidar, {}, path, &intensity).lasers, 0u);
  const LaserGainStats stats = NormaliseLaserGains(LaserGainOptions{}, points, lidar, laser, path, &intensity);
  EXPECT_EQ(stats.lasers, 1u);
  EXPECT_EQ(stats.normalised, 0u);  // far from the path, and alone: nothing to compare with
  EXPECT_EQ(intensity.front(), 0.7F);
}


// A laser that happens to sweep mostly paint (a crosswalk) has no other gain than its
// neighbours: compared cell by cell with the lasers that saw the same road, it keeps its
// intensities, where matching each laser's own median would dim its paint to asphalt.
TEST(LaserGain, ALaserThatSweepsMostlyPaintKeepsItsGain) {
  std::mt19937& random = test::Random();
  std::normal_distribution<float> texture(0.0F, 0.02F);
  std::uniform_real_distribution<float> along(0.0F, 20.0F);
  std::uniform_real_distribution<float> across(-3.0F, 3.0F);
  std::uniform_real_distribution<float> stripe_across(0.5F, 2.5F);
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint8_t> lidar;
  std::vector<std::uint16_t> laser;
  std::vector<float> intensity;
  const auto paint = [](const Eigen::Vector3f& p) { return p.y() > 0.5F && p.y() < 2.5F; };
  for (int i = 0; i < 20000; ++i) {  // laser 1 everywhere, laser 2 mostly on the painted band
    for (std::uint16_t l : {1, 2}) {
      const bool on_band = l == 2 && i % 10 != 0;
      const Eigen::Vector3f p(along(random), on_band ? stripe_across(random) : across(random), 0.0F);
      points.push_back(p);
      lidar.push_back(0);
      laser.push_back(l);
      intensity.push_back((paint(p) ? 0.8F : 0.2F) + texture(random));
    }
  }
  std::vector<Eigen::Vector3f> path;
  for (float x = 0.0F; x <= 20.0F; x += 1.0F) path.emplace_back(x, 0.0F, 1.0F);
  const std::vector<float> before = intensity;
  const LaserGainStats stats =
      NormaliseLaserGains(LaserGainOptions{}, points, lidar, laser, path, &intensity);
  EXPECT_EQ(stats.normalised, 2u);
  for (std::size_t i = 0; i < intensity.size(); ++i) {
    ASSERT_NEAR(intensity[i], before[i], 0.05F * before[i]) << "point " << i << " laser " << laser[i];
  }
}

}  // namespace
}  // namespace roadcalib
