// The simulator's traffic: cars are where their speed and lane put them at each instant, rays
// meet them there (and not where they were), lane changes end in the new lane, and scene files
// describe them or say what is wrong.
#include "render/sim/traffic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "calib/io/input_error.h"
#include "render/sim/scene_description.h"
#include "render/sim/sim_scene.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib::sim {
namespace {

RoadCenterline StraightRoad() { return RoadCenterline({{200.0, 0.0}}); }

TEST(Traffic, CarsMoveAlongTheirLaneAtTheirSpeed) {
  MovingCar follower;
  follower.at_m = 10.0;
  follower.offset_m = -1.75;
  follower.speed_mps = 10.0;
  MovingCar oncoming = follower;
  oncoming.at_m = 100.0;
  oncoming.offset_m = 1.75;
  oncoming.speed_mps = -12.0;
  const RoadCenterline road = StraightRoad();
  const Traffic traffic({follower, oncoming}, road);
  const Eigen::Isometry3d a = traffic.T_world_car(0, 2.0);
  EXPECT_NEAR(a.translation().x(), 30.0, 1e-9);
  EXPECT_NEAR(a.translation().y(), -1.75, 1e-9);
  EXPECT_NEAR((a.linear() * Eigen::Vector3d::UnitX()).x(), 1.0, 1e-9);
  const Eigen::Isometry3d b = traffic.T_world_car(1, 2.0);
  EXPECT_NEAR(b.translation().x(), 76.0, 1e-9);
  // The oncoming car faces the other way.
  EXPECT_NEAR((b.linear() * Eigen::Vector3d::UnitX()).x(), -1.0, 1e-9);
}

TEST(Traffic, ARayMeetsACarWhereItIsAtTheRaysInstant) {
  MovingCar car;
  car.at_m = 20.0;
  car.offset_m = 0.0;
  car.speed_mps = 10.0;
  car.length_m = 4.0;
  const RoadCenterline road = StraightRoad();
  const Traffic traffic({car}, road);
  // A horizontal ray along the road from x = 0 at 1 m height: the car's rear face is at
  // x = 20 + 10 t - 2.
  const Eigen::Vector3d origin(0.0, 0.0, 1.0);
  const Eigen::Vector3d along(1.0, 0.0, 0.0);
  for (double t : {0.0, 1.5, 3.0}) {
    const auto hit = traffic.Trace(origin, along, 0.0, 200.0, t);
    ASSERT_TRUE(hit) << "t " << t;
    EXPECT_NEAR(hit->distance_m, 18.0 + 10.0 * t, 1e-9);
    EXPECT_NEAR(hit->normal.x(), -1.0, 1e-9);  // facing the ray
  }
  // A ray under the body (below its clearance) passes, and one that ends before the car misses.
  EXPECT_FALSE(traffic.Trace({0.0, 0.0, 0.1}, along, 0.0, 200.0, 0.0));
  EXPECT_FALSE(traffic.Trace(origin, along, 0.0, 17.0, 0.0));
}

TEST(Traffic, ALaneChangeEndsInTheNewLaneTurnedTowardsIt) {
  MovingCar car;
  car.at_m = 0.0;
  car.offset_m = -1.75;
  car.speed_mps = 15.0;
  car.change_at_s = 2.0;
  car.change_to_m = 1.75;
  car.change_s = 1.0;
  const RoadCenterline road = StraightRoad();
  const Traffic traffic({car}, road);
  EXPECT_NEAR(traffic.T_world_car(0, 1.9).translation().y(), -1.75, 1e-9);
  const Eigen::Isometry3d mid = traffic.T_world_car(0, 2.5);
  EXPECT_NEAR(mid.translation().y(), 0.0, 1e-9);
  EXPECT_GT((mid.linear() * Eigen::Vector3d::UnitX()).y(), 0.1);  // heading left
  const Eigen::Isometry3d after = traffic.T_world_car(0, 3.5);
  EXPECT_NEAR(after.translation().y(), 1.75, 1e-9);
  EXPECT_NEAR((after.linear() * Eigen::Vector3d::UnitX()).y(), 0.0, 1e-9);
}

TEST(Traffic, SceneFilesDescribeTrafficAndNameWhatIsWrong) {
  const std::string road = "name: t\nroad:\n  centerline:\n    - straight_m: 100\n";
  const SceneDescription scene = ParseSceneDescription(
      road + "traffic:\n  - {at_m: -13, offset_m: -1.75, speed_mps: 10, change_at_s: 2, "
             "change_to_m: 1.75}\n",
      "t.yaml");
  ASSERT_EQ(scene.traffic.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.traffic[0].at_m, -13.0);
  EXPECT_DOUBLE_EQ(scene.traffic[0].change_to_m, 1.75);
  try {
    ParseSceneDescription(road + "traffic:\n  - {at_m: 5, height_m: 1.0, clearance_m: 1.2}\n",
                          "t.yaml");
    FAIL() << "a car whose body starts above its roof was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clearance_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseSceneDescription(road + "traffic:\n  - {at_m: 5, colour: red}\n", "t.yaml"),
               InputError);
}

TEST(Traffic, TheDefaultSceneHasTrafficAndTheStaticWorldDoesNot) {
  const SimScene scene(LoadSceneDescription(test::SceneFile("straight_crosswalk")));
  ASSERT_GE(scene.description().traffic.size(), 4u);
  // Looking back along the ego lane from 1 m above the road at the start: the following car.
  const Eigen::Isometry3d T_world_car = scene.traffic().T_world_car(0, 0.0);
  const Eigen::Vector3d target = T_world_car * Eigen::Vector3d(0.0, 0.0, 1.0);
  const Eigen::Vector3d origin(target.x() + 18.0, target.y(), 1.0);
  const Eigen::Vector3d ray = (target - origin).normalized();
  const auto with_traffic = scene.TraceAt(0.0, origin, ray, 0.0, 100.0);
  ASSERT_TRUE(with_traffic);
  EXPECT_EQ(with_traffic->surface.material, Material::kVehicle);
  EXPECT_LT(with_traffic->distance_m, 18.0);
  const auto static_world = scene.Trace(origin, ray, 0.0, 100.0);
  EXPECT_TRUE(!static_world || static_world->distance_m > 18.0);
}

}  // namespace
}  // namespace roadcalib::sim
