// Segment angles, the vanishing-point vote (eq. 4-6) on known segments and on the simulated
// straight road.
#include "calib/stereo/vanishing_point.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <random>

#include "calib/stereo/stereo_analysis.h"
#include "tests/calib/stereo/stereo_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

LineSegment Segment(double u0, double v0, double u1, double v1) {
  LineSegment s;
  s.start = Eigen::Vector2d(u0, v0);
  s.end = Eigen::Vector2d(u1, v1);
  return s;
}

TEST(SegmentAngle, IsTheUndirectedAngleAtTheCentre) {
  const LineSegment s = Segment(0, 0, 10, 0);  // centre (5, 0)
  EXPECT_NEAR(SegmentAngleDeg(s, Eigen::Vector2d(100, 0)), 0.0, 1e-9);
  EXPECT_NEAR(SegmentAngleDeg(s, Eigen::Vector2d(-100, 0)), 0.0, 1e-9);  // behind: same line
  EXPECT_NEAR(SegmentAngleDeg(s, Eigen::Vector2d(5, 7)), 90.0, 1e-9);
  EXPECT_NEAR(SegmentAngleDeg(s, Eigen::Vector2d(15, 10)), 45.0, 1e-9);
  EXPECT_NEAR(SegmentAngleDeg(s, Eigen::Vector2d(-5, 10)), 45.0, 1e-9);
}

// Segments on rays from a known point (with a little angular noise) vote it in; every one of
// them is a voting line and each gives nearly the full weight.
TEST(VanishingPointVote, FindsTheCommonPointOfConvergingSegments) {
  const Eigen::Vector2d truth(333.0, 104.0);
  std::normal_distribution<double> noise_deg(0.0, 0.1);
  std::vector<LineSegment> segments;
  for (int i = 0; i < 30; ++i) {
    const double angle = (20.0 + 140.0 * i / 29.0 + noise_deg(test::Random())) * M_PI / 180.0;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const double r0 = 60.0 + 3.0 * i;
    segments.push_back(Segment(truth.x() + r0 * dir.x(), truth.y() + r0 * dir.y(),
                               truth.x() + (r0 + 40) * dir.x(), truth.y() + (r0 + 40) * dir.y()));
  }
  segments.push_back(Segment(10, 250, 600, 252));  // a near-horizontal outlier elsewhere
  const VanishingPoint vp =
      VoteVanishingPoint(segments, 110.0, cv::Size(640, 280), VanishingPointOptions{});
  ASSERT_TRUE(vp.found);
  EXPECT_LT((vp.point - truth).norm(), 1.5);
  EXPECT_GE(vp.voting_lines, 29);
  EXPECT_GT(vp.confidence, 29 * 3.0);    // each vote >= 1 / rho1 = 0.33; with 0.1 deg noise ~10
  EXPECT_LE(vp.confidence, 31 * 10.0);   // eq. 4 caps a vote at 10
  EXPECT_EQ(vp.window, cv::Rect(160, 75, 320, 70));  // W_w x W_h around (319.5, 110)
}

TEST(VanishingPointVote, NoSegmentsNoVanishingPoint) {
  const VanishingPoint vp = VoteVanishingPoint({}, 100.0, cv::Size(640, 280), {});
  EXPECT_FALSE(vp.found);
  EXPECT_EQ(vp.voting_lines, 0);
}

TEST(RoadSegments, KeepsSteepSegmentsInsideTheMaskOnly) {
  cv::Mat image(200, 300, CV_8U, cv::Scalar(60));
  cv::line(image, cv::Point(100, 190), cv::Point(140, 90), cv::Scalar(220), 5);  // steep marking
  cv::rectangle(image, cv::Point(160, 150), cv::Point(260, 158), cv::Scalar(220), cv::FILLED);
  cv::line(image, cv::Point(20, 190), cv::Point(20, 80), cv::Scalar(220), 5);  // off the road
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8U);
  mask(cv::Rect(60, 80, 230, 120)).setTo(255);
  const std::vector<LineSegment> segments = DetectRoadSegments(image, mask, SegmentOptions{});
  ASSERT_FALSE(segments.empty());
  for (const LineSegment& s : segments) {
    EXPECT_GT(s.Center().x(), 90.0);   // not the line off the road
    EXPECT_LT(s.Center().x(), 150.0);  // not the horizontal bar's long edges
  }
}

// The true vanishing point of the straight road is the projection of the vehicle's forward
// axis; the vote lands within 4 px of it at 640x280 (0.6 deg; measured at most 2.5 px).
TEST(VanishingPointVote, WithinAFewPixelsOfTheTruthOnStraightRoad) {
  const Drive& drive = test::StraightDrive();
  const Eigen::Vector2d truth = test::TrueVanishingPoint(drive);
  StereoAnalysisOptions options;
  options.fit_plane = false;
  for (std::size_t i = 0; i < drive.frames.size(); i += 4) {
    const ImageAnalysis analysis = AnalyseImage(drive, drive.frames[i], options);
    ASSERT_TRUE(analysis.vanishing.found) << analysis.message;
    EXPECT_LT((analysis.vanishing.point - truth).norm(), 4.0)
        << "frame " << i << " at " << analysis.vanishing.point.transpose();
    EXPECT_NEAR(analysis.profile.horizon_v, truth.y(), 3.0);
  }
}

}  // namespace
}  // namespace roadcalib
