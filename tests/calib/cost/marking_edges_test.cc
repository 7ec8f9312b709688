// The camera's paint-only edges (CostLevelOptions::marking_edges): a bright stripe on asphalt
// with grain and a shadow across it gives the stripe's borders and nothing of the shadow's.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/cost/cost_image.h"
#include "calib/cost/edge_alignment_cost.h"
#include "render/rendered_view.h"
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

// EdgeAlignmentOptions::Edges::kPaint: on a render whose asphalt is noisy (sigma 0.05) and holed
// (every fifth row empty, as between a real scanner's rings), the LiDAR's paint is the bright
// stripe and hardly anything else; against a camera image with the same stripe, the mean
// distance of the LiDAR's paint to the camera's is lowest where the two lie on each other.
TEST(PaintAlignment, TheLidarsPaintIsTheStripeAndAlignsWithTheCamerasPaint) {
  const int width = 300;
  const int height = 120;
  // The horizon far above the image: the camera's paint mask opens each row with a line a
  // quarter of v - cy long, longer than the stripe's 9 px on every row.
  const double cy = -40.0;
  std::mt19937& random = test::Random();
  std::normal_distribution<double> noise(0.0, 0.05);
  const auto stripe = [](int u, int shift) { return std::abs(u - (150 + shift)) < 5; };
  const auto render = [&](int shift) {
    RenderedView view = MakeEmptyView(width, height);
    for (int v = 0; v < height; ++v) {
      if (v % 5 == 0) continue;
      for (int u = 0; u < width; ++u) {
        view.intensity.at<float>(v, u) =
            static_cast<float>((stripe(u, shift) ? 0.65 : 0.35) + noise(random));
        view.valid.at<std::uint8_t>(v, u) = 255;
        view.point_index.at<std::int32_t>(v, u) = v * width + u;
      }
    }
    return view;
  };
  CostImage image;
  image.grey = cv::Mat(height, width, CV_8U, cv::Scalar(90));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (stripe(u, 0)) image.grey.at<std::uint8_t>(v, u) = 200;
    }
  }
  image.road_mask = cv::Mat(height, width, CV_8U, cv::Scalar(255));
  const PinholeCamera camera{width, height, 300.0, 300.0, 149.5, cy};
  CostLevelOptions level_options;
  level_options.scale = 1.0;
  level_options.marking_regions = true;
  const CostLevelImage level = PrepareCostLevel(image, camera, level_options);
  EXPECT_EQ(level.edge_distance_px.at<float>(60, 150), 0.0F) << "G is 0 on the camera's paint";

  EdgeAlignmentOptions options;
  options.edges = EdgeAlignmentOptions::Edges::kPaint;
  const cv::Mat weights = LidarEdgeWeights(render(0), level, options);
  double on_stripe = 0.0;
  double elsewhere = 0.0;
  for (int v = 20; v < height - 5; ++v) {
    for (int u = 20; u < width - 20; ++u) {
      const double w = weights.at<float>(v, u);
      if (stripe(u, 0)) on_stripe += w;
      if (std::abs(u - 150) > 8) elsewhere += w;
    }
  }
  EXPECT_GT(on_stripe, 0.5 * 9 * 95) << "the stripe, holes and all";
  EXPECT_LT(elsewhere, 0.05 * on_stripe) << "the asphalt's noise taken for paint";

  const EdgeAlignmentCost cost(options);
  const auto distance = [&](int shift) {
    const RenderedView view = render(shift);
    const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
    const cv::Mat smoothed = SmoothedRenderIntensity(view, level, options);
    return *cost.Evaluate(CostInput{level, view, smoothed, identity, identity});
  };
  const double aligned = distance(0);
  EXPECT_LT(aligned, 0.1);
  for (int side : {-1, 1}) {  // a third of the stripe off the camera's paint, then two thirds
    const double third = distance(3 * side);
    EXPECT_GT(third, aligned + 0.3) << "side " << side;
    EXPECT_GT(distance(6 * side), third + 1.0) << "side " << side;
  }
}

// EdgeAlignmentOptions::gap_close_px: a render whose every fifth row is empty (the gaps between
// a real scanner's rings) keeps no edge 2 px from its empty pixels; with its 1-2 px gaps closed
// first, the stripe's edges on every row are kept, and the large empty part stays empty.
TEST(EdgeGaps, ClosingTheGapsBetweenRingsKeepsTheEdgesBesideThem) {
  const int width = 200;
  const int height = 100;
  RenderedView view = MakeEmptyView(width, height);
  for (int v = 0; v < height; ++v) {
    if (v % 5 == 0) continue;
    for (int u = 0; u < 150; ++u) {  // columns 150.. are a large hole
      view.intensity.at<float>(v, u) = std::abs(u - 80) < 5 ? 0.7F : 0.3F;
      view.valid.at<std::uint8_t>(v, u) = 255;
      view.point_index.at<std::int32_t>(v, u) = v * width + u;
    }
  }
  CostImage image;
  image.grey = cv::Mat(height, width, CV_8U, cv::Scalar(90));
  image.road_mask = cv::Mat(height, width, CV_8U, cv::Scalar(255));
  const PinholeCamera camera{width, height, 200.0, 200.0, 99.5, -40.0};
  CostLevelOptions level_options;
  level_options.scale = 1.0;
  const CostLevelImage level = PrepareCostLevel(image, camera, level_options);
  const auto stripe_edges = [&](int gap_close_px) {
    EdgeAlignmentOptions options;
    options.gap_close_px = gap_close_px;
    const cv::Mat weights = LidarEdgeWeights(view, level, options);
    return std::make_pair(cv::sum(weights(cv::Rect(70, 5, 20, 90)))[0],
                          cv::sum(weights(cv::Rect(146, 0, 54, height)))[0]);
  };
  const auto [open_stripe, open_hole] = stripe_edges(0);
  const auto [closed_stripe, closed_hole] = stripe_edges(1);
  EXPECT_LT(open_stripe, 1.0) << "every row lies within 2 px of a gap";
  EXPECT_GT(closed_stripe, 2 * 0.8 * 90) << "both sides of the stripe on most rows";
  EXPECT_EQ(closed_hole, 0.0) << "the large hole and the border beside it stay out";
  EXPECT_EQ(open_hole, 0.0);
}

}  // namespace
}  // namespace roadcalib
