// ComputeDisparity against the disparity the true road plane predicts, for a left and a right
// calibrated camera, at full and sub-sampled resolution.
#include "calib/stereo/disparity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

#include "calib/io/native_drive.h"
#include "tests/calib/stereo/stereo_fixtures.h"

namespace roadcalib {
namespace {

struct PlaneAgreement {
  double valid_fraction = 0.0;  // of the checked road pixels with a disparity
  double median_error_px = 1e9;
};

// Checks the lower 40 % of rows, central 50 % of columns (road in the straight scene).
PlaneAgreement CompareWithTruePlane(const Drive& drive, const cv::Mat& disparity) {
  Eigen::Vector3d n;
  double d = 0.0;
  test::TruePlane(drive, &n, &d);
  const PinholeCamera& camera = drive.stereo.camera;
  std::vector<double> errors;
  int checked = 0;
  for (int v = camera.height * 6 / 10; v < camera.height; ++v) {
    for (int u = camera.width / 4; u < camera.width * 3 / 4; ++u) {
      const Eigen::Vector3d ray = camera.Unproject(Eigen::Vector2d(u, v), 1.0);  // z = 1
      const double z = -d / n.dot(ray);
      const double expected = drive.stereo.DisparityFromDepth(z);
      ++checked;
      const float measured = disparity.at<float>(v, u);
      if (measured > 0.0f) errors.push_back(std::abs(measured - expected));
    }
  }
  PlaneAgreement result;
  result.valid_fraction = static_cast<double>(errors.size()) / checked;
  if (errors.empty()) return result;
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  result.median_error_px = errors[errors.size() / 2];
  return result;
}

cv::Mat Disparity(const Drive& drive, int frame, const DisparityOptions& options) {
  const StereoFrame& f = drive.frames[frame];
  return ComputeDisparity(drive.LoadImage(f), drive.LoadImage(f, true),
                          drive.stereo.PartnerIsRight(), options);
}

// Road pixels of the simulated drive are matched to within a pixel (median 0.73 px measured at
// 640x280: SGBM on the simulator's fine, noisy asphalt texture scatters by about +-1 px per
// pixel, without bias that the plane fit would see: see road_plane_test).
TEST(Disparity, LeftCameraMatchesTheTrueRoadPlane) {
  const Drive& drive = test::StraightDrive();
  const cv::Mat disparity = Disparity(drive, 0, DisparityOptions{});
  EXPECT_EQ(disparity.size(), cv::Size(drive.stereo.camera.width, drive.stereo.camera.height));
  EXPECT_EQ(disparity.type(), CV_32F);
  const PlaneAgreement agreement = CompareWithTruePlane(drive, disparity);
  EXPECT_GT(agreement.valid_fraction, 0.95);
  EXPECT_LT(agreement.median_error_px, 1.0);
}

// The right camera as the calibrated one (partner on the left): the images are mirrored so the
// disparity is still that of the calibrated camera's pixels; matched naively it is wrong.
TEST(Disparity, RightCameraIsTheReferenceToo) {
  DriveLoadOptions load;
  load.camera = 1;
  const Drive right = LoadNativeDrive(test::StraightDrive().source, load);
  ASSERT_FALSE(right.stereo.PartnerIsRight());
  const cv::Mat image = right.LoadImage(right.frames[0]);
  const cv::Mat image_copy = image.clone();
  const cv::Mat disparity =
      ComputeDisparity(image, right.LoadImage(right.frames[0], true), false, DisparityOptions{});
  EXPECT_EQ(cv::norm(image, image_copy, cv::NORM_INF), 0.0) << "the input image was modified";
  const PlaneAgreement agreement = CompareWithTruePlane(right, disparity);
  EXPECT_GT(agreement.valid_fraction, 0.95);
  EXPECT_LT(agreement.median_error_px, 1.0);

  const cv::Mat naive =
      ComputeDisparity(image, right.LoadImage(right.frames[0], true), true, DisparityOptions{});
  const PlaneAgreement wrong = CompareWithTruePlane(right, naive);
  EXPECT_TRUE(wrong.valid_fraction < 0.5 || wrong.median_error_px > 2.0);
}

TEST(Disparity, SubsampledModeStaysCloseToTheTruth) {
  DisparityOptions options;
  options.downscale = 2;
  const Drive& drive = test::StraightDrive();
  const PlaneAgreement agreement = CompareWithTruePlane(drive, Disparity(drive, 0, options));
  EXPECT_GT(agreement.valid_fraction, 0.9);
  EXPECT_LT(agreement.median_error_px, 1.5);  // matched at 320x140
}

TEST(Disparity, BadInputThrows) {
  const cv::Mat grey(40, 60, CV_8U, cv::Scalar(100));
  EXPECT_THROW(ComputeDisparity(grey, cv::Mat(40, 50, CV_8U), true, {}), std::invalid_argument);
  EXPECT_THROW(ComputeDisparity(grey, cv::Mat(40, 60, CV_8UC3), true, {}), std::invalid_argument);
  EXPECT_THROW(ComputeDisparity(cv::Mat(), grey, true, {}), std::invalid_argument);
  DisparityOptions bad;
  bad.block_size = 4;
  EXPECT_FALSE(bad.Check());
  EXPECT_THROW(ComputeDisparity(grey, grey, true, bad), std::invalid_argument);
}

}  // namespace
}  // namespace roadcalib
