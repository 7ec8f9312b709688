// The v-disparity, the road profile pi, the horizon and the road mask against the simulator.
#include "calib/stereo/road_profile.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "calib/stereo/disparity.h"
#include "tests/calib/stereo/stereo_fixtures.h"

namespace roadcalib {
namespace {

cv::Mat Disparity(const Drive& drive, int frame) {
  const StereoFrame& f = drive.frames[frame];
  return ComputeDisparity(drive.LoadImage(f), drive.LoadImage(f, true), true, DisparityOptions{});
}

TEST(VDisparity, CountsPixelsPerRowAndDisparity) {
  cv::Mat disparity(4, 10, CV_32F, cv::Scalar(kInvalidDisparity));
  disparity.row(1).setTo(3.2f);
  disparity.at<float>(2, 0) = 7.6f;
  disparity.at<float>(3, 0) = 50.0f;  // beyond max_disparity: dropped
  const cv::Mat v = ComputeVDisparity(disparity, 20);
  ASSERT_EQ(v.size(), cv::Size(21, 4));
  EXPECT_EQ(v.at<int>(1, 3), 10);
  EXPECT_EQ(v.at<int>(2, 8), 1);
  EXPECT_EQ(cv::sum(v)[0], 11.0);
}

// For a flat road, d(v) = (B |n_y| / h) (v - v_h): slope 0.312 and horizon row 118.5 for the
// simulated rig at half resolution (f 400 px, B 0.5 m, h 1.6 m, pitch 3 deg).
TEST(RoadProfile, SlopeAndHorizonOfTheSimulatedRoad) {
  const Drive& drive = test::StraightDrive();
  Eigen::Vector3d n;
  double h = 0.0;
  test::TruePlane(drive, &n, &h);
  const double true_slope = drive.stereo.BaselineM() * -n.y() / h;
  const double true_horizon = test::TrueVanishingPoint(drive).y();
  for (int frame : {0, 12, 24}) {
    const RoadProfile profile =
        FitRoadProfile(ComputeVDisparity(Disparity(drive, frame), 160), RoadProfileOptions{});
    ASSERT_TRUE(profile.found) << profile.message;
    EXPECT_NEAR(profile.slope, true_slope, 0.03 * true_slope) << "frame " << frame;
    EXPECT_NEAR(profile.horizon_v, true_horizon, 3.0) << "frame " << frame;
  }
}

// IoU > 0.75 against the simulator's mask (asphalt and paint). Measured 0.83-0.87: what is lost
// is the road within about 10 m of the horizon, where a road pixel's disparity (< 5 px at half
// resolution) is within the mask tolerance of the kerb and sidewalk's, and the closing/opening
// at the borders; 0.75 leaves room for SGBM changes, while a mask that swallowed the sidewalks
// (IoU about 0.6) or lost the near road (the left border before padding: 0.70) fails.
TEST(RoadMask, OverlapsTheSimulatorsRoad) {
  const Drive& drive = test::StraightDrive();
  for (int frame : {0, 9, 18}) {
    const cv::Mat disparity = Disparity(drive, frame);
    const RoadProfileOptions options;
    const RoadProfile profile = FitRoadProfile(ComputeVDisparity(disparity, 160), options);
    const cv::Mat mask = ComputeRoadMask(disparity, profile, options);
    const double iou = test::MaskIou(mask, test::TruthMask(drive, "road_mask", frame));
    EXPECT_GT(iou, 0.75) << "frame " << frame;
    RecordProperty("iou_frame_" + std::to_string(frame), std::to_string(iou));
  }
}

// A flat road's disparity (d = 0.3 (v - 40)) with no disparity in a blob inside the road, in one
// at the image's left border and in a larger one inside: with the filling on, the hole the road
// surrounds becomes road; the one at the border and the one above the size limit stay out.
TEST(RoadMask, FillsTheHolesTheRoadSurroundsWhenAsked) {
  cv::Mat disparity(200, 300, CV_32F, cv::Scalar(kInvalidDisparity));
  for (int v = 41; v < disparity.rows; ++v) disparity.row(v).setTo(0.3f * (v - 40));
  const cv::Rect inside(100, 120, 20, 20), at_border(0, 150, 20, 20), large(180, 90, 60, 60);
  for (const cv::Rect& hole : {inside, at_border, large}) disparity(hole).setTo(kInvalidDisparity);
  RoadProfile profile;
  profile.found = true;
  profile.slope = 0.3;
  profile.intercept = -12.0;
  profile.horizon_v = 40.0;
  RoadProfileOptions options;
  const auto road_in = [](const cv::Mat& mask, const cv::Rect& r) {
    return cv::countNonZero(mask(r)) / static_cast<double>(r.area());
  };
  const cv::Mat as_matched = ComputeRoadMask(disparity, profile, options);
  EXPECT_LT(road_in(as_matched, inside), 0.5);
  options.mask_fill_holes_fraction = 0.02;  // 1200 pixels: the 400 inside, not the 3600
  const cv::Mat filled = ComputeRoadMask(disparity, profile, options);
  EXPECT_EQ(road_in(filled, inside), 1.0);
  EXPECT_LT(road_in(filled, at_border), 0.5);
  EXPECT_LT(road_in(filled, large), 0.5);
  EXPECT_EQ(cv::countNonZero(filled.rowRange(0, 40)), 0) << "above the horizon";
}

TEST(RoadProfile, NoRoadIsAResultNotACrash) {
  const RoadProfileOptions options;
  const cv::Mat nothing(100, 200, CV_32F, cv::Scalar(kInvalidDisparity));
  RoadProfile profile = FitRoadProfile(ComputeVDisparity(nothing, 160), options);
  EXPECT_FALSE(profile.found);
  EXPECT_NE(profile.message.find("no road"), std::string::npos);
  EXPECT_EQ(cv::countNonZero(ComputeRoadMask(nothing, profile, options)), 0);

  const cv::Mat wall(100, 200, CV_32F, cv::Scalar(20.0f));  // one disparity on every row
  profile = FitRoadProfile(ComputeVDisparity(wall, 160), options);
  EXPECT_FALSE(profile.found);
  EXPECT_NE(profile.message.find("road-like slope"), std::string::npos);
}

}  // namespace
}  // namespace roadcalib
