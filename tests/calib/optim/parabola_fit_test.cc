// The least-squares parabola of the Calibrator's fit along the road.
#include "calib/optim/parabola_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace roadcalib {
namespace {

TEST(FitParabola, RecoversAParabolaThroughExactSamples) {
  std::vector<double> s, f;
  for (int k = -4; k <= 4; ++k) {
    s.push_back(k / 4.0);
    f.push_back(3.0 * (s.back() - 0.3) * (s.back() - 0.3) + 7.0);
  }
  const Parabola p = FitParabola(s, f);
  EXPECT_NEAR(p.a, 3.0, 1e-12);
  EXPECT_NEAR(p.b, -1.8, 1e-12);
  EXPECT_NEAR(p.c, 7.27, 1e-12);
  EXPECT_TRUE(p.OpensUpwards());
  EXPECT_NEAR(p.Vertex(), 0.3, 1e-12);
}

TEST(FitParabola, FindsTheBottomOfABowlUnderBumpsThatHoldALocalSearch) {
  // A shallow bowl (0.2 deep over the range, as f_sum along the road on the dashes drive) under
  // bumps of 0.05: the lowest sample lies far from the bowl's bottom, the vertex near it.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> bump(-0.05, 0.05);
  std::vector<double> s, f;
  for (int k = -20; k <= 20; ++k) {
    s.push_back(k / 20.0);
    f.push_back(0.2 * (s.back() + 0.15) * (s.back() + 0.15) + 0.04 * std::sin(25.0 * s.back()) +
                bump(random));
  }
  const Parabola p = FitParabola(s, f);
  ASSERT_TRUE(p.OpensUpwards());
  EXPECT_NEAR(p.Vertex(), -0.15, 0.1);
  EXPECT_NEAR(p.a, 0.2, 0.1);
}

TEST(FitParabola, ACurveThatFallsAlongTheRangeOpensDownwards) {
  const Parabola p = FitParabola({-1.0, -0.5, 0.0, 0.5, 1.0}, {1.0, 1.9, 2.0, 1.9, 1.0});
  EXPECT_FALSE(p.OpensUpwards());
}

TEST(FitParabola, FewerThanThreeDistinctOffsetsOrUnevenInputsAreRefused) {
  EXPECT_THROW(FitParabola({0.0, 1.0, 1.0}, {1.0, 2.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(FitParabola({0.0, 1.0, 2.0}, {1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace roadcalib
