// Road markings are solid: a LiDAR beam that grazes the road towards a marking meets its paint at
// the marking's edge, never the asphalt beneath it, from either side.
#include "render/sim/road_markings.h"

#include <gtest/gtest.h>

#include "render/sim/sim_scene.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib::sim {
namespace {

// The first stripe of the default scene's zebra crossing, as road coordinates.
struct Stripe {
  double s_near = 0.0;  // the edge met first when driving
  double s_far = 0.0;
  double d_mid = 0.0;
};

Stripe FirstCrossingStripe(const SceneDescription& scene) {
  const Crosswalk& c = scene.crosswalks.at(0);
  const double right = -scene.road.width_right_m + 0.4;  // as AddRoadMarkings lays the stripes
  return {c.at_m, c.at_m + c.depth_m, right + c.stripe_m / 2};
}

// Traces from `from_s` along the road, 5 degrees below the horizontal, towards the asphalt 1 cm
// inside the edge at `edge_s`, and returns the road coordinate s where the beam stops and what
// it met.
struct Met {
  double s = 0.0;
  Material material = Material::kGround;
};

Met GrazingBeam(const SimScene& scene, double from_s, double edge_s, double d) {
  const double inside_s = edge_s + (edge_s > from_s ? 0.01 : -0.01);
  const Eigen::Vector2d target_xy = scene.centerline().ToWorld(inside_s, d);
  const Eigen::Vector2d origin_xy = scene.centerline().ToWorld(from_s, d);
  const double run = (target_xy - origin_xy).norm();
  const Eigen::Vector3d origin(origin_xy.x(), origin_xy.y(), run * std::tan(5.0 * M_PI / 180.0));
  const Eigen::Vector3d target(target_xy.x(), target_xy.y(), 0.0);
  const auto traced = scene.Trace(origin, (target - origin).normalized(), 0.0, 100.0);
  if (!traced) return {};
  const Eigen::Vector2d hit_xy = traced->surface.p_world.head<2>();
  const double along = (hit_xy - origin_xy).dot((target_xy - origin_xy).normalized());
  return {from_s + (edge_s > from_s ? along : -along), traced->surface.material};
}

TEST(RoadMarkings, AGrazingBeamMeetsThePaintAtTheEdgeNotTheAsphaltBeneath) {
  const SimScene scene(LoadSceneDescription(test::SceneFile("straight_crosswalk")));
  const Stripe stripe = FirstCrossingStripe(scene.description());
  // 1 cm inside the edge a 5-degree beam is 0.9 mm up, under the paint's top: through a floating
  // top it would reach the asphalt beneath.
  ASSERT_GT(scene.description().road.paint_thickness_m, 0.01 * std::tan(5.0 * M_PI / 180.0));
  for (const bool from_behind : {true, false}) {
    SCOPED_TRACE(from_behind ? "beam towards the near edge" : "beam towards the far edge");
    const double edge = from_behind ? stripe.s_near : stripe.s_far;
    const double from = from_behind ? edge - 10.0 : edge + 10.0;
    const Met met = GrazingBeam(scene, from, edge, stripe.d_mid);
    EXPECT_EQ(met.material, Material::kPaint);
    EXPECT_NEAR(met.s, edge, 0.002);  // at the side of the marking, not inside it
  }
  // Beside the stripe, in the gap, the same beam reaches the asphalt.
  const double gap_d = stripe.d_mid + scene.description().crosswalks[0].stripe_m;
  EXPECT_EQ(GrazingBeam(scene, stripe.s_near - 10.0, stripe.s_near, gap_d).material,
            Material::kAsphalt);
}

}  // namespace
}  // namespace roadcalib::sim
