#include "calib/io/trajectory.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "render/geometry/rigid_transform.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

Eigen::Isometry3d Pose(double x, double yaw) {
  Vector6d v;
  v << x, 0.0, 0.0, 0.0, 0.0, yaw;
  return FromXyzRpy(v);
}

TEST(Trajectory, InterpolatesOnSe3BetweenSamples) {
  const Trajectory trajectory({0.0, 1.0, 2.0}, {Pose(0, 0), Pose(10, 0.2), Pose(30, 0.4)});
  EXPECT_TRUE(test::PosesNear(Pose(0, 0), trajectory.T_world_vehicle(0.0), 1e-12, 1e-12));
  EXPECT_TRUE(test::PosesNear(Pose(30, 0.4), trajectory.T_world_vehicle(2.0), 1e-12, 1e-12));
  EXPECT_TRUE(test::PosesNear(Pose(5, 0.1), trajectory.T_world_vehicle(0.5), 1e-12, 1e-12));
  EXPECT_TRUE(test::PosesNear(Pose(25, 0.35), trajectory.T_world_vehicle(1.75), 1e-12, 1e-12));
}

TEST(Trajectory, RefusesTimesOutsideItsSpanWithAClearMessage) {
  const Trajectory trajectory({10.0, 11.0}, {Pose(0, 0), Pose(1, 0)});
  EXPECT_TRUE(trajectory.Covers(10.0));
  EXPECT_FALSE(trajectory.Covers(11.001));
  try {
    trajectory.T_world_vehicle(9.5);
    FAIL() << "no exception";
  } catch (const std::out_of_range& error) {
    EXPECT_NE(std::string(error.what()).find("outside the poses"), std::string::npos);
  }
}

TEST(Trajectory, RejectsTimestampsOutOfOrder) {
  EXPECT_THROW(Trajectory({0.0, 2.0, 1.0}, {Pose(0, 0), Pose(1, 0), Pose(2, 0)}),
               std::invalid_argument);
  EXPECT_THROW(Trajectory({0.0, 0.0}, {Pose(0, 0), Pose(1, 0)}), std::invalid_argument);
  EXPECT_THROW(Trajectory({0.0}, {Pose(0, 0), Pose(1, 0)}), std::invalid_argument);
}

TEST(Trajectory, PathLengthFollowsThePathInsideTheWindow) {
  // An L-shaped path: 10 m east, then 10 m north.
  Eigen::Isometry3d corner = Eigen::Isometry3d::Identity();
  corner.translation() << 10, 0, 0;
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.translation() << 10, 10, 0;
  const Trajectory trajectory({0.0, 1.0, 2.0}, {Eigen::Isometry3d::Identity(), corner, end});
  EXPECT_NEAR(trajectory.PathLengthM(0.0, 2.0), 20.0, 1e-12);
  EXPECT_NEAR(trajectory.PathLengthM(0.5, 1.5), 10.0, 1e-12);
  EXPECT_NEAR(trajectory.PathLengthM(-5.0, 0.5), 5.0, 1e-12);  // clamped to the poses
}

}  // namespace
}  // namespace roadcalib
