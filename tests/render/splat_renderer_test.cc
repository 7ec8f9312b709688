#include "render/splat_renderer.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <algorithm>
#include <cmath>

#include "render/disc_raycaster.h"
#include "render/visibility.h"
#include "tests/render/synthetic_map.h"

namespace roadcalib {
namespace {

// How far a splat render is from the ray-cast reference.
struct Agreement {
  double valid_iou = 0.0;
  double mean_intensity_error = 0.0;  // over pixels valid in both
  double depth_within_2pct = 0.0;     // fraction of pixels valid in both
};

Agreement Compare(const RenderedView& reference, const RenderedView& splat) {
  Agreement a;
  cv::Mat both, either;
  cv::bitwise_and(reference.valid, splat.valid, both);
  cv::bitwise_or(reference.valid, splat.valid, either);
  a.valid_iou = static_cast<double>(cv::countNonZero(both)) / cv::countNonZero(either);
  double error = 0.0;
  int depth_ok = 0;
  const int n = cv::countNonZero(both);
  for (int v = 0; v < both.rows; ++v) {
    for (int u = 0; u < both.cols; ++u) {
      if (!both.at<uchar>(v, u)) continue;
      error += std::abs(reference.intensity.at<float>(v, u) - splat.intensity.at<float>(v, u));
      const float d = reference.depth_m.at<float>(v, u);
      if (std::abs(splat.depth_m.at<float>(v, u) - d) < 0.02F * d) ++depth_ok;
    }
  }
  a.mean_intensity_error = error / n;
  a.depth_within_2pct = static_cast<double>(depth_ok) / n;
  return a;
}

class SplatAgainstRaycast : public testing::Test {
 protected:
  void SetUp() override {
    scene_.wall = true;
    map_ = scene_.Build();
    raycaster_ = std::make_unique<DiscRaycaster>(device_, map_);
  }
  test::StripedRoad scene_;
  PointMap map_;
  EmbreeDevice device_;
  std::unique_ptr<DiscRaycaster> raycaster_;
  PinholeCamera camera_ = test::SmallCamera();
};

TEST_F(SplatAgainstRaycast, SameValidPixelsAndIntensities) {
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(8.0);
  for (double scale : {1.0, 0.5}) {
    RenderOptions options;
    options.scale = scale;
    const RenderedView reference = raycaster_->Render(camera_, T_cam_world, options);
    SplatRenderer all_points(map_);
    const Agreement a = Compare(reference, all_points.Render(camera_, T_cam_world, options));
    // Measured 0.998 / 0.016 / 0.998 at full scale, 0.996 / 0.035 / 0.963 at half scale, where a
    // pixel spans several discs far away and the two renderers may sample different ones.
    EXPECT_GT(a.valid_iou, 0.99) << "scale " << scale;
    EXPECT_LT(a.mean_intensity_error, 0.04) << "scale " << scale;
    EXPECT_GT(a.depth_within_2pct, 0.95) << "scale " << scale;
  }
}

TEST_F(SplatAgainstRaycast, VisibleSetFromTheRaycasterServesNearbyPoses) {
  // As the optimiser uses it: the points visible near the pose, sampled at the scale the splat
  // renders at, still reproduce the reference 1 degree and 5 cm away.
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(8.0);
  Eigen::Isometry3d moved = T_cam_world;
  moved.prerotate(Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitY()));
  moved.pretranslate(Eigen::Vector3d(0.05, 0.0, 0.0));
  for (double scale : {1.0, 0.5}) {
    VisibilityOptions visibility;
    visibility.scale = scale;
    SplatRenderer splat(map_);
    splat.SetVisiblePoints(FindVisiblePoints(*raycaster_, camera_, T_cam_world, visibility));
    // About one point per pixel of the widened image, not the whole map.
    const double widened_pixels = (320 + 80) * (140 + 80) * scale * scale;
    EXPECT_LT(splat.VisibleCount(), widened_pixels);
    RenderOptions options;
    options.scale = scale;
    for (const Eigen::Isometry3d& pose : {T_cam_world, moved}) {
      const Agreement a =
          Compare(raycaster_->Render(camera_, pose, options), splat.Render(camera_, pose, options));
      EXPECT_GT(a.valid_iou, 0.99) << "scale " << scale;
      EXPECT_LT(a.mean_intensity_error, 0.05) << "scale " << scale;  // aliasing far away
    }
  }
}

TEST_F(SplatAgainstRaycast, ASplatMadeWithItsVisibleSetRendersAsOneGivenItLater) {
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(8.0);
  VisibilityOptions visibility;
  visibility.scale = 0.5;
  const VisibleSet visible = FindVisiblePoints(*raycaster_, camera_, T_cam_world, visibility);
  ASSERT_LT(visible.points.size(), map_.size());
  SplatRenderer later(map_);
  later.SetVisiblePoints(visible);
  const SplatRenderer made_with(map_, SplatOptions{}, visible);
  EXPECT_EQ(made_with.VisibleCount(), visible.points.size());
  RenderOptions options;
  options.scale = 0.5;
  const RenderedView a = later.Render(camera_, T_cam_world, options);
  const RenderedView b = made_with.Render(camera_, T_cam_world, options);
  ASSERT_GT(a.ValidCount(), 0);
  EXPECT_EQ(cv::norm(a.point_index, b.point_index, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.intensity, b.intensity, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.depth_m, b.depth_m, cv::NORM_INF), 0.0);
}

TEST_F(SplatAgainstRaycast, WallOccludesTheRoadInTheSplatToo) {
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(5.0);
  const RenderedView splat = SplatRenderer(map_).Render(camera_, T_cam_world, RenderOptions{});
  int wall_pixels = 0, wall_shown = 0;
  for (int v = 0; v < camera_.height; ++v) {
    for (int u = 0; u < camera_.width; ++u) {
      const auto hit = test::TraceAnalytic(scene_, camera_, T_cam_world, u, v);
      if (!hit || !hit->on_wall) continue;
      ++wall_pixels;
      if (splat.valid.at<uchar>(v, u) && splat.intensity.at<float>(v, u) == scene_.wall_intensity) {
        ++wall_shown;
      }
    }
  }
  ASSERT_GT(wall_pixels, 1000);
  EXPECT_GT(wall_shown, 0.95 * wall_pixels);
}

TEST_F(SplatAgainstRaycast, RendersOnlyInsideTheRegion) {
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(8.0);
  RenderOptions options;
  options.region = cv::Mat::zeros(camera_.height, camera_.width, CV_8U);
  options.region(cv::Rect(0, 90, 320, 50)).setTo(255);
  const RenderedView view = SplatRenderer(map_).Render(camera_, T_cam_world, options);
  EXPECT_EQ(cv::countNonZero(view.valid(cv::Rect(0, 0, 320, 90))), 0);
  EXPECT_GT(cv::countNonZero(view.valid(cv::Rect(0, 90, 320, 50))), 0.95 * 320 * 50);
}

TEST_F(SplatAgainstRaycast, ResultDoesNotDependOnTheThreadSchedule) {
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(8.0);
  for (const bool blend : {false, true}) {
    SplatOptions options;
    options.blend = blend;
    const SplatRenderer splat(map_, options);
    const RenderedView a = splat.Render(camera_, T_cam_world, RenderOptions{});
    for (int run = 0; run < 3; ++run) {
      const RenderedView b = splat.Render(camera_, T_cam_world, RenderOptions{});
      ASSERT_EQ(cv::norm(a.point_index, b.point_index, cv::NORM_INF), 0.0) << "blend " << blend;
      ASSERT_EQ(cv::norm(a.intensity, b.intensity, cv::NORM_INF), 0.0) << "blend " << blend;
    }
  }
}

TEST_F(SplatAgainstRaycast, ABlendedRenderAgreesWithTheReferenceAndKeepsTheWallApart) {
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(5.0);
  SplatOptions options;
  options.blend = true;
  const RenderedView blended = SplatRenderer(map_, options).Render(camera_, T_cam_world, {});
  const Agreement a = Compare(raycaster_->Render(camera_, T_cam_world, {}), blended);
  EXPECT_GT(a.valid_iou, 0.99);
  EXPECT_LT(a.mean_intensity_error, 0.05);
  // The road's discs behind the wall are not of the wall's surface: none of their intensity
  // (0.1 or 0.9) is mixed into the wall's 0.5.
  int wall_pixels = 0, wall_pure = 0;
  for (int v = 0; v < camera_.height; ++v) {
    for (int u = 0; u < camera_.width; ++u) {
      const auto hit = test::TraceAnalytic(scene_, camera_, T_cam_world, u, v);
      if (!hit || !hit->on_wall || !blended.valid.at<uchar>(v, u)) continue;
      ++wall_pixels;
      wall_pure += std::abs(blended.intensity.at<float>(v, u) - scene_.wall_intensity) < 1e-3F;
    }
  }
  ASSERT_GT(wall_pixels, 1000);
  EXPECT_GT(wall_pure, 0.95 * wall_pixels);
}

// How often a pixel's intensity jumps by more than half the stripes' contrast between renders
// 1 mm apart, as the camera slides 4 cm sideways across the stripes (pixels valid in both
// renders), drawing the visible set as the optimiser does.
int JumpsOfAPixel(bool blend) {
  const test::StripedRoad scene;
  const PointMap map = scene.Build();
  const PinholeCamera camera = test::SmallCamera();
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, map);
  const Eigen::Isometry3d start = test::RoadCameraPose_T_cam_world(8.0);
  SplatOptions options;
  options.blend = blend;
  SplatRenderer splat(map, options);
  splat.SetVisiblePoints(FindVisiblePoints(raycaster, camera, start, VisibilityOptions{}));
  RenderedView previous = splat.Render(camera, start, RenderOptions{});
  int jumps = 0;
  for (int step = 1; step <= 40; ++step) {
    const Eigen::Isometry3d pose = start * Eigen::Translation3d(0.0, -0.001 * step, 0.0);
    RenderedView view = splat.Render(camera, pose, RenderOptions{});
    cv::Mat both, change;
    cv::bitwise_and(previous.valid, view.valid, both);
    cv::absdiff(previous.intensity, view.intensity, change);
    cv::Mat jumped = change > 0.4F;
    cv::bitwise_and(jumped, both, jumped);
    jumps += cv::countNonZero(jumped);
    previous = std::move(view);
  }
  return jumps;
}

TEST(SplatBlend, PixelsChangeGraduallyWhenThePoseMovesLittle) {
  // Nearest-centre pixels jump from a dark disc's 0.1 to a bright one's 0.9 as a stripe edge
  // crosses them; blended ones pass through the values between wherever the drawn discs
  // overlap, so the costs computed on the render change nearly continuously with the pose.
  const int nearest = JumpsOfAPixel(false);
  const int blended = JumpsOfAPixel(true);
  EXPECT_GT(nearest, 1000);  // measured 2073
  EXPECT_LT(blended, nearest / 20);  // measured 24, where neighbouring drawn discs leave a gap

}

// The bright stripes' share of the road pixels, in a render and in the analytic image.
double BrightShare(const RenderedView& view, const test::StripedRoad& scene,
                   const PinholeCamera& camera, const Eigen::Isometry3d& T_cam_world,
                   double* analytic_share) {
  int road = 0, bright = 0, analytic_bright = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const auto hit = test::TraceAnalytic(scene, camera, T_cam_world, u, v);
      if (!hit || hit->on_wall || !view.valid.at<uchar>(v, u)) continue;
      ++road;
      bright += view.intensity.at<float>(v, u) > 0.5F;
      analytic_bright += hit->intensity > 0.5F;
    }
  }
  *analytic_share = static_cast<double>(analytic_bright) / road;
  return static_cast<double>(bright) / road;
}

TEST(SplatRelief, ARaisedMarkingKeepsItsWidthWhenTheMapSaysHowFarItStandsProud) {
  // Markings 2 mm proud of the asphalt, as the map keeps them with keep_marking_relief: along a
  // grazing ray they are nearer than the asphalt discs they overlap by far more than the centre
  // preference, so without relief_m the depth test hands them those discs' pixels.
  const test::StripedRoad scene;
  PointMap map = scene.Build();
  map.relief_m.assign(map.size(), 0.0F);
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (map.intensity[i] > 0.5F) {
      map.points_world[i].z() += 0.002F;
      map.relief_m[i] = 0.002F;
    }
  }
  ASSERT_EQ(map.Problem(), "");
  const PinholeCamera camera = test::SmallCamera();
  const Eigen::Isometry3d T_cam_world = test::RoadCameraPose_T_cam_world(8.0);
  double analytic = 0.0;
  const double with_relief =
      BrightShare(SplatRenderer(map).Render(camera, T_cam_world, RenderOptions{}), scene, camera,
                  T_cam_world, &analytic);
  map.relief_m.clear();
  const double without_relief =
      BrightShare(SplatRenderer(map).Render(camera, T_cam_world, RenderOptions{}), scene, camera,
                  T_cam_world, &analytic);
  ASSERT_GT(analytic, 0.3);
  EXPECT_NEAR(with_relief / analytic, 1.0, 0.02);
  EXPECT_GT(without_relief, with_relief + 0.03 * analytic);  // measured 1.053 against 1.010
}

TEST(SplatRelief, AMapWithReliefForSomePointsOnlyIsAProblem) {
  PointMap map = test::StripedRoad{}.Build();
  map.relief_m.assign(map.size() - 1, 0.0F);
  EXPECT_NE(map.Problem(), "");
}

}  // namespace
}  // namespace roadcalib
