// The road plane refined on the pair's intensities: a textured plane rendered into both cameras
// of a rectified pair is found again from a start centimetres and a third of a degree away.
#include "calib/stereo/photometric_plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace roadcalib {
namespace {

constexpr double kTexelM = 0.05;  // the texture's resolution on the road

StereoRig Rig(double partner_x_m) {
  StereoRig rig;
  rig.camera = PinholeCamera{640, 240, 360.0, 360.0, 319.5, 99.5};
  rig.partner_x_m = partner_x_m;
  return rig;
}

cv::Mat Texture() {
  cv::Mat texture(1024, 1024, CV_32F);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> grey(0.0F, 255.0F);
  for (int v = 0; v < texture.rows; ++v) {
    for (int u = 0; u < texture.cols; ++u) texture.at<float>(v, u) = grey(random);
  }
  cv::GaussianBlur(texture, texture, cv::Size(), 2.0);
  cv::normalize(texture, texture, 20.0, 235.0, cv::NORM_MINMAX);
  return texture;
}

// The camera at `centre` (frame of the calibrated camera) looking down +z at the plane
// n . p + h = 0; pixels that do not see it within 40 m are black.
cv::Mat Render(const cv::Mat& texture, const PinholeCamera& camera, const Eigen::Vector3d& centre,
               const Eigen::Vector3d& n, double h) {
  cv::Mat image = cv::Mat::zeros(camera.height, camera.width, CV_8U);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
      const double t = -(h + n.dot(centre)) / n.dot(ray);
      if (!(t > 0.0 && t < 40.0)) continue;
      const Eigen::Vector3d p = centre + t * ray;
      const float x = static_cast<float>(p.x() / kTexelM + texture.cols / 2);
      const float z = static_cast<float>(p.z() / kTexelM);
      if (x < 0 || z < 0 || x >= texture.cols - 1 || z >= texture.rows - 1) continue;
      cv::Mat sample;
      cv::getRectSubPix(texture, cv::Size(1, 1), cv::Point2f(x, z), sample);
      image.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(sample.at<float>(0, 0));
    }
  }
  return image;
}

RoadPlane Plane(const Eigen::Vector3d& n, double h) {
  RoadPlane plane;
  plane.found = true;
  plane.normal = n.normalized();
  plane.distance_m = h;
  return plane;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

void ExpectRecoversThePlane(double partner_x_m) {
  const StereoRig rig = Rig(partner_x_m);
  const Eigen::Vector3d n = Eigen::Vector3d(0.01, -1.0, 0.02).normalized();
  const double h = 1.65;
  const cv::Mat texture = Texture();
  const cv::Mat image = Render(texture, rig.camera, Eigen::Vector3d::Zero(), n, h);
  const cv::Mat partner =
      Render(texture, rig.camera, Eigen::Vector3d(partner_x_m, 0.0, 0.0), n, h);
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8U);
  mask.rowRange(120, image.rows).setTo(255);
  // Start 3 cm high and pitched by 0.3 degree, as far as SGBM's plane is from the truth.
  const Eigen::Vector3d start_normal =
      Eigen::AngleAxisd(0.3 * M_PI / 180.0, Eigen::Vector3d::UnitX()) * n;
  const PhotometricPlaneResult result = RefineRoadPlanePhotometric(
      image, partner, mask, rig, Plane(start_normal, h + 0.03), PhotometricPlaneOptions{});
  ASSERT_TRUE(result.refined) << result.message;
  EXPECT_NEAR(result.plane.distance_m, h, 0.003);
  EXPECT_LT(AngleDeg(result.plane.normal, n), 0.02);
  EXPECT_LT(result.rms_residual, result.rms_residual_before);
  EXPECT_GT(result.pixels, 2000);
}

TEST(PhotometricPlane, RecoversATexturedRoadWithThePartnerOnTheRight) { ExpectRecoversThePlane(0.54); }

TEST(PhotometricPlane, RecoversATexturedRoadWithThePartnerOnTheLeft) { ExpectRecoversThePlane(-0.54); }

TEST(PhotometricPlane, AnUntexturedRoadKeepsThePlaneAndSaysWhy) {
  const StereoRig rig = Rig(0.54);
  const cv::Mat flat(rig.camera.height, rig.camera.width, CV_8U, cv::Scalar(90));
  cv::Mat mask = cv::Mat::zeros(flat.size(), CV_8U);
  mask.rowRange(120, flat.rows).setTo(255);
  const RoadPlane start = Plane(Eigen::Vector3d(0.0, -1.0, 0.0), 1.65);
  const PhotometricPlaneResult result =
      RefineRoadPlanePhotometric(flat, flat, mask, rig, start, PhotometricPlaneOptions{});
  EXPECT_FALSE(result.refined);
  EXPECT_NE(result.message.find("too few textured road pixels"), std::string::npos);
  EXPECT_DOUBLE_EQ(result.plane.distance_m, 1.65);
}

}  // namespace
}  // namespace roadcalib
