// The road plane M = (n, d) from disparity: exact on synthetic disparity, within 1 deg and 3 cm
// of the simulator's truth.
#include "calib/stereo/road_plane.h"

#include <gtest/gtest.h>

#include "calib/stereo/stereo_analysis.h"
#include "tests/calib/stereo/stereo_fixtures.h"

namespace roadcalib {
namespace {

StereoRig Rig() {
  StereoRig rig;
  rig.camera = PinholeCamera{400, 200, 350.0, 350.0, 199.5, 99.5};
  rig.partner_x_m = 0.5;
  return rig;
}

TEST(RoadPlane, RecoversAPlaneFromItsDisparity) {
  const StereoRig rig = Rig();
  const Eigen::Vector3d n = Eigen::Vector3d(0.02, -0.99, -0.06).normalized();
  const double d = 1.7;
  cv::Mat disparity(200, 400, CV_32F, cv::Scalar(kInvalidDisparity));
  cv::Mat mask = cv::Mat::zeros(200, 400, CV_8U);
  for (int v = 120; v < 200; ++v) {
    for (int u = 0; u < 400; ++u) {
      const double z = -d / n.dot(rig.camera.Unproject(Eigen::Vector2d(u, v), 1.0));
      disparity.at<float>(v, u) = static_cast<float>(rig.DisparityFromDepth(z));
      mask.at<std::uint8_t>(v, u) = 255;
    }
  }
  const RoadPlane plane = FitRoadPlane(disparity, mask, rig, RoadPlaneOptions{});
  ASSERT_TRUE(plane.found) << plane.message;
  EXPECT_LT((plane.normal - n).norm(), 1e-4);
  EXPECT_NEAR(plane.distance_m, d, 1e-3);
  EXPECT_NEAR(plane.SignedDistance(Eigen::Vector3d::Zero()), d, 1e-3);  // the camera is above
  EXPECT_GT(plane.inliers, 0.95 * plane.points);
}

TEST(RoadPlane, TooFewPointsIsAResult) {
  const cv::Mat disparity(200, 400, CV_32F, cv::Scalar(20.0f));
  cv::Mat mask = cv::Mat::zeros(200, 400, CV_8U);
  mask(cv::Rect(0, 0, 5, 5)).setTo(255);
  const RoadPlane plane = FitRoadPlane(disparity, mask, Rig(), RoadPlaneOptions{});
  EXPECT_FALSE(plane.found);
  EXPECT_NE(plane.message.find("too few road points"), std::string::npos);
}

// Normal within 1 deg and distance within 3 cm of the truth (measured: 0.2 deg, 1.5 cm at
// half resolution), on every frame checked; n points up out of the road (-y in frame cam).
TEST(RoadPlane, MatchesTheSimulatorsRoad) {
  const Drive& drive = test::StraightDrive();
  Eigen::Vector3d n_true;
  double d_true = 0.0;
  test::TruePlane(drive, &n_true, &d_true);
  for (std::size_t i = 0; i < drive.frames.size(); i += 6) {
    const ImageAnalysis analysis = AnalyseImage(drive, drive.frames[i], StereoAnalysisOptions{});
    ASSERT_TRUE(analysis.plane.found) << analysis.plane.message;
    const double angle_deg =
        std::acos(std::clamp(analysis.plane.normal.dot(n_true), -1.0, 1.0)) * 180.0 / M_PI;
    EXPECT_LT(angle_deg, 1.0) << "frame " << i;
    EXPECT_NEAR(analysis.plane.distance_m, d_true, 0.03) << "frame " << i;
    EXPECT_LT(analysis.plane.normal.y(), -0.9);
    EXPECT_LT(analysis.plane.rms_m, 0.03);
  }
}

}  // namespace
}  // namespace roadcalib
