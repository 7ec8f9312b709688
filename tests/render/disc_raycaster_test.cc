#include "render/disc_raycaster.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "tests/render/synthetic_map.h"

namespace roadcalib {
namespace {

struct Comparison {
  int analytic = 0;       // pixels whose ray meets the scene
  int covered = 0;        // ... that the render fills
  int intensity_ok = 0;   // ... with the scene's intensity
  int depth_ok = 0;       // ... within 1% of the true depth
  int spurious = 0;       // pixels filled where the ray meets nothing
};

Comparison CompareWithAnalytic(const RenderedView& view, const test::StripedRoad& scene,
                               const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world) {
  Comparison c;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const auto hit = test::TraceAnalytic(scene, camera, T_cam_world, u, v);
      const bool valid = view.valid.at<uchar>(v, u) != 0;
      if (!hit) {
        c.spurious += valid ? 1 : 0;
        continue;
      }
      ++c.analytic;
      if (!valid) continue;
      ++c.covered;
      // Near a stripe border a disc of the other stripe may own the pixel: judged elsewhere.
      const double border_distance = std::abs(
          std::remainder(hit->point_world.y(), 0.5 * scene.stripe_period_m));
      if (!hit->on_wall && border_distance < 2.0 * scene.spacing_m) {
        ++c.intensity_ok;
      } else if (std::abs(view.intensity.at<float>(v, u) - hit->intensity) < 1e-6F) {
        ++c.intensity_ok;
      }
      if (std::abs(view.depth_m.at<float>(v, u) - hit->depth_m) < 0.01 * hit->depth_m) ++c.depth_ok;
    }
  }
  return c;
}

// A scene's map with its ray caster and the small test camera.
struct RaycastScene {
  explicit RaycastScene(const test::StripedRoad& scene) : map(scene.Build()), raycaster(device, map) {}
  PointMap map;
  EmbreeDevice device;
  DiscRaycaster raycaster;
  PinholeCamera camera = test::SmallCamera();
};

TEST(DiscRaycaster, StripedPlaneMatchesTheAnalyticImage) {
  const test::StripedRoad scene;
  const RaycastScene fixture(scene);
  const PointMap& map = fixture.map;
  const DiscRaycaster& raycaster = fixture.raycaster;
  const PinholeCamera& camera = fixture.camera;
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(12.0);
  const RenderedView view = raycaster.Render(camera, T_cam_world, RenderOptions{});
  const Comparison c = CompareWithAnalytic(view, scene, camera, T_cam_world);
  ASSERT_GT(c.analytic, camera.width * camera.height / 3);
  EXPECT_GT(c.covered, 0.995 * c.analytic);       // hole-free
  EXPECT_LT(c.spurious, 0.01 * c.analytic);       // only at the plane's border
  EXPECT_GT(c.intensity_ok, 0.995 * c.covered);   // right away from stripe borders
  EXPECT_GT(c.depth_ok, 0.99 * c.covered);
  // Every valid pixel names the map point it shows.
  for (int v = 0; v < view.valid.rows; ++v) {
    for (int u = 0; u < view.valid.cols; ++u) {
      const int index = view.point_index.at<int>(v, u);
      ASSERT_EQ(index >= 0, view.valid.at<uchar>(v, u) != 0);
      if (index >= 0) {
        ASSERT_EQ(view.intensity.at<float>(v, u), map.intensity[static_cast<std::size_t>(index)]);
      }
    }
  }
}

TEST(DiscRaycaster, WallHidesTheRoadBehindIt) {
  test::StripedRoad scene;
  scene.wall = true;
  const RaycastScene fixture(scene);
  const DiscRaycaster& raycaster = fixture.raycaster;
  const PinholeCamera& camera = fixture.camera;
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(5.0);
  const RenderedView view = raycaster.Render(camera, T_cam_world, RenderOptions{});
  int wall_pixels = 0, wall_shown = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const auto hit = test::TraceAnalytic(scene, camera, T_cam_world, u, v);
      if (!hit || !hit->on_wall) continue;
      ++wall_pixels;
      if (view.valid.at<uchar>(v, u) && view.intensity.at<float>(v, u) == scene.wall_intensity &&
          std::abs(view.depth_m.at<float>(v, u) - hit->depth_m) < 0.1) {
        ++wall_shown;
      }
    }
  }
  ASSERT_GT(wall_pixels, 1000);
  EXPECT_GT(wall_shown, 0.97 * wall_pixels);
}

TEST(DiscRaycaster, RendersARegionAndReducedScales) {
  const test::StripedRoad scene;
  const RaycastScene fixture(scene);
  const DiscRaycaster& raycaster = fixture.raycaster;
  const PinholeCamera& camera = fixture.camera;
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(12.0);
  const RenderedView full = raycaster.Render(camera, T_cam_world, RenderOptions{});

  RenderOptions masked;
  masked.region = cv::Mat::zeros(camera.height, camera.width, CV_8U);
  masked.region(cv::Rect(100, 80, 60, 40)).setTo(255);
  const RenderedView region = raycaster.Render(camera, T_cam_world, masked);
  cv::Mat outside;
  cv::bitwise_and(region.valid, ~masked.region, outside);
  EXPECT_EQ(cv::countNonZero(outside), 0);
  cv::Mat inside_full;
  full.valid.copyTo(inside_full, masked.region);
  EXPECT_EQ(cv::countNonZero(region.valid), cv::countNonZero(inside_full));
  EXPECT_EQ(cv::norm(region.intensity, full.intensity, cv::NORM_INF, masked.region), 0.0);

  RenderOptions half;
  half.scale = 0.5;
  const RenderedView small = raycaster.Render(camera, T_cam_world, half);
  EXPECT_EQ(small.valid.cols, 160);
  EXPECT_EQ(small.valid.rows, 70);
  const Comparison c = CompareWithAnalytic(small, scene, camera.Scaled(0.5), T_cam_world);
  EXPECT_GT(c.covered, 0.99 * c.analytic);
  EXPECT_GT(c.intensity_ok, 0.99 * c.covered);
}

// The rays go to Embree in packets along a row; a row whose width is no whole number of packets
// ends in a partial one, whose pixels must be those of the same rays in a wider image.
TEST(DiscRaycaster, ARowsLastPartialPacketCastsTheSameRays) {
  const test::StripedRoad scene;
  const RaycastScene fixture(scene);
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(12.0);
  const RenderedView full = fixture.raycaster.Render(fixture.camera, T_cam_world, RenderOptions{});
  for (const int width : {fixture.camera.width - 3, fixture.camera.width - 9, 5}) {
    PinholeCamera narrow = fixture.camera;
    narrow.width = width;
    const RenderedView part = fixture.raycaster.Render(narrow, T_cam_world, RenderOptions{});
    const cv::Rect columns(0, 0, width, fixture.camera.height);
    ASSERT_GT(cv::countNonZero(part.valid), 0) << width;
    EXPECT_EQ(cv::norm(part.valid, full.valid(columns), cv::NORM_INF), 0.0) << width;
    EXPECT_EQ(cv::norm(part.point_index, full.point_index(columns), cv::NORM_INF), 0.0) << width;
    EXPECT_EQ(cv::norm(part.depth_m, full.depth_m(columns), cv::NORM_INF), 0.0) << width;
  }
}

}  // namespace
}  // namespace roadcalib
