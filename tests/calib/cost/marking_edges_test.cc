// The camera's paint-only edges (CostLevelOptions::marking_edges): a bright stripe on asphalt
// with grain and a shadow across it gives the stripe's borders and nothing of the shadow's.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/cost/cost_image.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

TEST(MarkingEdges, ThePaintIsFoundAndTheShadowAndTheGrainAreNot) {
  const int width = 400;
  const int height = 200;
  const double cy = 40.0;  // rows below it are road
  cv::Mat grey(height, width, CV_8U);
  std::mt19937& random = test::Random();
  std::normal_distribution<double> grain(0.0, 6.0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double value = 110.0 + grain(random);
      // A stripe narrowing towards the horizon: 12 px wide at the bottom row.
      const double centre = 200.0 + 0.5 * (v - cy);
      const double half = 6.0 * (v - cy) / (height - 1 - cy);
      if (v > cy && std::abs(u - centre) < half) value = 220.0 + grain(random);
      // A shadow over the left half of the lower rows: a step 60 grey levels down.
      if (u < 150 && v > 120) value -= 60.0;
      grey.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(value);
    }
  }
  const cv::Mat mask = MarkingMask(grey, cy, CostLevelOptions{});
  int on_stripe = 0;
  int stripe_pixels = 0;
  int elsewhere = 0;
  for (int v = static_cast<int>(cy) + 20; v < height; ++v) {
    const double centre = 200.0 + 0.5 * (v - cy);
    const double half = 6.0 * (v - cy) / (height - 1 - cy);
    for (int u = 0; u < width; ++u) {
      const bool stripe = std::abs(u - centre) < half - 1.0;
      const bool near_stripe = std::abs(u - centre) < half + 2.0;
      if (stripe) {
        ++stripe_pixels;
        on_stripe += mask.at<std::uint8_t>(v, u) != 0;
      } else if (!near_stripe) {
        elsewhere += mask.at<std::uint8_t>(v, u) != 0;
      }
    }
  }
  EXPECT_GT(on_stripe, 0.9 * stripe_pixels);
  EXPECT_EQ(elsewhere, 0) << "the shadow's border or the grain taken for paint";
  // Canny of the grey image, the default, finds the shadow's border too.
  cv::Mat canny;
  cv::Canny(grey, canny, 30, 90);
  EXPECT_GT(cv::countNonZero(canny(cv::Rect(140, 125, 20, 70))), 30);
}

}  // namespace
}  // namespace roadcalib
