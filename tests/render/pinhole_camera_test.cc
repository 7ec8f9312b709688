#include "render/camera/pinhole_camera.h"

#include <gtest/gtest.h>

#include <random>

#include "render/camera/stereo_rig.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

PinholeCamera TestCamera() {
  PinholeCamera camera;
  camera.width = 1280;
  camera.height = 560;
  camera.fx = 800.0;
  camera.fy = 790.0;
  camera.cx = 640.5;
  camera.cy = 250.25;
  return camera;
}

TEST(PinholeCamera, ProjectUnprojectRoundTrip) {
  const PinholeCamera camera = TestCamera();
  std::uniform_real_distribution<double> u(0.0, camera.width), v(0.0, camera.height),
      depth(0.5, 100.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d uv(u(test::Random()), v(test::Random()));
    const double z = depth(test::Random());
    const Eigen::Vector3d p = camera.Unproject(uv, z);
    EXPECT_NEAR(p.z(), z, 1e-12);
    const auto back = camera.Project(p);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - uv).norm(), 1e-9);
    // The ray through uv is the unit direction of every point that projects there.
    EXPECT_LT((camera.Ray(uv) - p.normalized()).norm(), 1e-12);
  }
}

TEST(PinholeCamera, PrincipalPointAndAxes) {
  const PinholeCamera camera = TestCamera();
  const auto centre = camera.Project({0.0, 0.0, 5.0});
  ASSERT_TRUE(centre);
  EXPECT_DOUBLE_EQ(centre->x(), camera.cx);
  EXPECT_DOUBLE_EQ(centre->y(), camera.cy);
  // x right and y down: a point right of and below the axis lands right of and below centre.
  const auto right_down = camera.Project({1.0, 1.0, 5.0});
  EXPECT_GT(right_down->x(), camera.cx);
  EXPECT_GT(right_down->y(), camera.cy);
  EXPECT_FALSE(camera.Project({0.0, 0.0, -1.0}).has_value());
  EXPECT_FALSE(camera.Project({0.0, 0.0, 0.0}).has_value());
  EXPECT_TRUE(camera.K().isApprox(PinholeCamera::FromK(camera.K(), 1280, 560).K()));
}

TEST(PinholeCamera, ContainsCoversExactlyThePixelArea) {
  const PinholeCamera camera = TestCamera();
  EXPECT_TRUE(camera.Contains({-0.5, -0.5}));
  EXPECT_TRUE(camera.Contains({1279.49, 559.49}));
  EXPECT_FALSE(camera.Contains({1279.5, 10.0}));
  EXPECT_FALSE(camera.Contains({10.0, -0.51}));
}

TEST(PinholeCamera, ScaledCameraSeesTheSameImageArea) {
  const PinholeCamera camera = TestCamera();
  const PinholeCamera half = camera.Scaled(0.5);
  EXPECT_EQ(half.width, 640);
  EXPECT_EQ(half.height, 280);
  const Eigen::Vector3d p(1.3, -0.4, 7.0);
  const Eigen::Vector2d full_uv = *camera.Project(p);
  const Eigen::Vector2d half_uv = *half.Project(p);
  // Pixel-area alignment: u' = (u + 0.5) * s - 0.5.
  EXPECT_LT((half_uv - ((full_uv.array() + 0.5) * 0.5 - 0.5).matrix()).norm(), 1e-9);
}

TEST(PinholeCamera, ProblemNamesWhatIsWrong) {
  PinholeCamera camera = TestCamera();
  EXPECT_TRUE(camera.Check());
  camera.fx = 0.0;
  EXPECT_NE(camera.Problem().find("focal"), std::string::npos);
  camera = TestCamera();
  camera.width = 0;
  EXPECT_NE(camera.Problem().find("size"), std::string::npos);
}

TEST(StereoRig, DepthAndDisparityAreInverse) {
  StereoRig rig{TestCamera(), 0.5};
  EXPECT_TRUE(rig.PartnerIsRight());
  EXPECT_DOUBLE_EQ(rig.BaselineM(), 0.5);
  EXPECT_NEAR(rig.DisparityFromDepth(10.0), 40.0, 1e-12);  // 800 * 0.5 / 10
  EXPECT_NEAR(rig.DepthFromDisparity(rig.DisparityFromDepth(23.0)), 23.0, 1e-12);
  // Disparity matches the geometry: the partner at x = +b sees a point b metres further left.
  const Eigen::Vector3d p(0.7, 0.2, 12.0);
  const double u_cam = rig.camera.Project(p)->x();
  const double u_partner = rig.camera.Project(p - Eigen::Vector3d(rig.partner_x_m, 0, 0))->x();
  EXPECT_NEAR(u_cam - u_partner, rig.DisparityFromDepth(p.z()), 1e-9);
}

}  // namespace
}  // namespace roadcalib
