#include "calib/optim/extrinsic_perturbation.h"

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace roadcalib {
namespace {

Eigen::Isometry3d ForwardCamera() {  // camera 1.6 m up, looking forward (x right = -y vehicle)
  Eigen::Isometry3d T_vehicle_cam = Eigen::Isometry3d::Identity();
  T_vehicle_cam.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_vehicle_cam.translation() << 1.8, 0.25, 1.6;
  return T_vehicle_cam.inverse();
}

TEST(ExtrinsicPerturbation, MovesTheCameraAlongTheVehiclesAxes) {
  const Eigen::Isometry3d T = ForwardCamera();
  Vector6d delta = Vector6d::Zero();
  delta[2] = 0.1;  // up
  const Eigen::Isometry3d up = PerturbExtrinsic(T, delta);
  EXPECT_TRUE((up.inverse().translation() - T.inverse().translation())
                  .isApprox(Eigen::Vector3d(0, 0, 0.1), 1e-12));
  EXPECT_LT(RotationAngle(up.inverse() * T), 1e-12);
  // Yaw turns the optical axis about the vehicle's up axis and keeps the centre.
  delta.setZero();
  delta[5] = 0.1;
  const Eigen::Isometry3d yawed = PerturbExtrinsic(T, delta).inverse();
  EXPECT_TRUE(yawed.translation().isApprox(T.inverse().translation(), 1e-12));
  EXPECT_NEAR(yawed.rotation().col(2).y(), std::sin(0.1), 1e-12);
}

TEST(ExtrinsicPerturbation, DeltaInvertsPerturb) {
  const Eigen::Isometry3d T = ForwardCamera();
  for (int i = 0; i < 100; ++i) {
    const Vector6d delta = RandomOffset(0.3, 0.05, static_cast<std::uint64_t>(i));
    const Vector6d back = ExtrinsicDelta(T, PerturbExtrinsic(T, delta));
    EXPECT_LT((back - delta).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ExtrinsicPerturbation, RandomOffsetsStayInsideTheirBoundsAndRepeat) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Vector6d delta = RandomOffset(0.3, 0.05, seed);
    EXPECT_LE(delta.head<3>().cwiseAbs().maxCoeff(), 0.3);
    EXPECT_LE(delta.tail<3>().cwiseAbs().maxCoeff(), 0.05);
    EXPECT_EQ(delta, RandomOffset(0.3, 0.05, seed));
  }
  EXPECT_NE(RandomOffset(0.3, 0.05, 1), RandomOffset(0.3, 0.05, 2));
}

}  // namespace
}  // namespace roadcalib
