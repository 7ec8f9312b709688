#include "render/geometry/rigid_transform.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/test_support.h"

namespace roadcalib {
namespace {

Vector6d RandomXyzRpy(double max_translation_m, double max_angle_rad) {
  std::uniform_real_distribution<double> t(-max_translation_m, max_translation_m);
  std::uniform_real_distribution<double> a(-max_angle_rad, max_angle_rad);
  std::mt19937& rng = test::Random();
  Vector6d v;
  v << t(rng), t(rng), t(rng), a(rng), a(rng) * 0.5, a(rng);  // pitch stays inside (-pi/2, pi/2)
  return v;
}

TEST(RigidTransform, XyzRpyRoundTripsThroughTheTransform) {
  for (int i = 0; i < 1000; ++i) {
    const Vector6d v = RandomXyzRpy(10.0, 3.1);
    const Vector6d back = ToXyzRpy(FromXyzRpy(v));
    EXPECT_LT((back - v).cwiseAbs().maxCoeff(), 1e-9) << v.transpose() << " -> " << back.transpose();
  }
}

TEST(RigidTransform, TransformRoundTripsThroughXyzRpy) {
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Isometry3d T = FromXyzRpy(RandomXyzRpy(5.0, 3.1));
    EXPECT_TRUE(test::PosesNear(T, FromXyzRpy(ToXyzRpy(T)), 1e-12, 1e-9));
  }
}

TEST(RigidTransform, RotationOrderIsYawPitchRoll) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): a pure yaw of 90 degrees turns x into y.
  const Eigen::Matrix3d R = RotationFromRpy(0.0, 0.0, M_PI / 2);
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // Roll is applied first: roll 90 then yaw 90 sends y to z (roll), z stays z under yaw.
  const Eigen::Matrix3d R2 = RotationFromRpy(M_PI / 2, 0.0, M_PI / 2);
  EXPECT_TRUE((R2 * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(RigidTransform, GimbalLockStillRoundTripsTheRotation) {
  Vector6d v;
  v << 1, 2, 3, 0.3, M_PI / 2, -0.2;
  const Eigen::Isometry3d T = FromXyzRpy(v);
  EXPECT_TRUE(test::PosesNear(T, FromXyzRpy(ToXyzRpy(T)), 1e-12, 1e-7));
}

TEST(RigidTransform, InterpolationHitsEndPointsAndMidpoint) {
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d T_a = FromXyzRpy(RandomXyzRpy(10.0, 3.0));
    const Eigen::Isometry3d T_b = FromXyzRpy(RandomXyzRpy(10.0, 3.0));
    EXPECT_TRUE(test::PosesNear(T_a, Interpolate(T_a, T_b, 0.0), 1e-12, 1e-9));
    EXPECT_TRUE(test::PosesNear(T_b, Interpolate(T_a, T_b, 1.0), 1e-12, 1e-9));
    const Eigen::Isometry3d T_mid = Interpolate(T_a, T_b, 0.5);
    EXPECT_LT((T_mid.translation() - 0.5 * (T_a.translation() + T_b.translation())).norm(), 1e-12);
    // The midpoint rotation lies halfway along the geodesic: equal angles to both ends.
    const double to_a = RotationAngle(T_a.inverse() * T_mid);
    const double to_b = RotationAngle(T_mid.inverse() * T_b);
    EXPECT_NEAR(to_a, to_b, 1e-9);
    EXPECT_NEAR(to_a + to_b, RotationAngle(T_a.inverse() * T_b), 1e-9);
  }
}

TEST(RigidTransform, TryMakeIsometryAcceptsRoundedRotationsAndRejectsOthers) {
  const Eigen::Isometry3d T = FromXyzRpy(RandomXyzRpy(2.0, 3.0));
  Eigen::Matrix4d rounded = T.matrix();
  for (int k = 0; k < 12; ++k) {
    rounded(k / 4, k % 4) = std::round(rounded(k / 4, k % 4) * 1e6) / 1e6;  // 6 decimals
  }
  Eigen::Isometry3d made;
  ASSERT_TRUE(TryMakeIsometry(rounded, &made));
  EXPECT_TRUE(test::PosesNear(T, made, 1e-6, 1e-5));
  EXPECT_LT((made.rotation() * made.rotation().transpose() - Eigen::Matrix3d::Identity()).norm(),
            1e-12);

  Eigen::Matrix4d scaled = T.matrix();
  scaled.topLeftCorner<3, 3>() *= 1.1;
  EXPECT_FALSE(TryMakeIsometry(scaled, &made));
  Eigen::Matrix4d mirrored = T.matrix();
  mirrored.col(0) *= -1.0;
  EXPECT_FALSE(TryMakeIsometry(mirrored, &made));
  Eigen::Matrix4d bad_row = T.matrix();
  bad_row(3, 0) = 0.5;
  EXPECT_FALSE(TryMakeIsometry(bad_row, &made));
}

}  // namespace
}  // namespace roadcalib
