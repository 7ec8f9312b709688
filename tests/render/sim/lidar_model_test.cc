// The LiDAR model: the VLP-16 beam pattern, the blocked forward sector and the intensity model.
#include "render/sim/lidar_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "render/common/angles.h"
#include "render/sim/sim_rig.h"

namespace roadcalib::sim {
namespace {

TEST(LidarModel, Vlp16BeamPattern) {
  const LidarSpec spec;
  ASSERT_EQ(spec.elevations_deg.size(), 16u);
  EXPECT_EQ(spec.RaysPerScan(), 16u * 1800u);
  std::set<long> elevations;
  for (std::size_t beam = 0; beam < 16; ++beam) {
    const Eigen::Vector3d d = BeamDirection(spec, beam, 0);
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    elevations.insert(std::lround(std::asin(d.z()) * kRadToDeg));
  }
  // 16 distinct beams, 2 degrees apart, from -15 to +15.
  ASSERT_EQ(elevations.size(), 16u);
  EXPECT_EQ(*elevations.begin(), -15);
  EXPECT_EQ(*elevations.rbegin(), 15);
  long previous = -17;
  for (long e : elevations) {
    EXPECT_EQ(e - previous, 2);
    previous = e;
  }
  // Consecutive azimuth steps are 0.2 degrees apart, turning clockwise.
  const Eigen::Vector3d a = BeamDirection(spec, 1, 100);
  const Eigen::Vector3d b = BeamDirection(spec, 1, 101);
  EXPECT_NEAR(std::acos(a.dot(b)) * kRadToDeg, 0.2 * std::cos(1.0 / kRadToDeg), 1e-6);
  EXPECT_LT(std::atan2(b.y(), b.x()), std::atan2(a.y(), a.x()));
}

TEST(LidarModel, MountBlocksTheForwardSectorAndTheBodyHidesRays) {
  const SimRig rig;
  for (const LidarSpec& spec : rig.lidars) {
    std::size_t blocked = 0;
    std::size_t forward_open = 0;
    for (std::size_t step = 0; step < 1800; step += 5) {
      for (std::size_t beam = 0; beam < spec.elevations_deg.size(); ++beam) {
        const Eigen::Vector3d d = BeamDirection(spec, beam, step);
        const Eigen::Vector3d d_vehicle = spec.T_vehicle_lidar.linear() * d;
        const double azimuth = std::atan2(d_vehicle.y(), d_vehicle.x()) * kRadToDeg;
        const bool is_blocked = BeamBlocked(spec, rig.body, d);
        blocked += is_blocked ? 1 : 0;
        if (std::abs(azimuth) < spec.blocked_half_angle_deg && !is_blocked) ++forward_open;
      }
    }
    EXPECT_EQ(forward_open, 0u) << spec.name;
    // The forward third and the rays into the roof are lost, most of the rest are kept.
    EXPECT_GT(blocked, 360u * 16u / 3u) << spec.name;
    EXPECT_LT(blocked, 360u * 16u * 3u / 4u) << spec.name;
  }
  // Straight down from the roof hits the vehicle body.
  LidarSpec flat;
  flat.T_vehicle_lidar.translation() = Eigen::Vector3d(1.0, 0.0, 1.9);
  flat.blocked_half_angle_deg = 0.0;
  EXPECT_TRUE(BeamBlocked(flat, VehicleBody{}, Eigen::Vector3d(-0.1, 0.0, -1.0).normalized()));
  EXPECT_FALSE(BeamBlocked(flat, VehicleBody{}, Eigen::Vector3d(-1.0, 0.0, 0.0)));
}

TEST(LidarModel, IntensityFallsWithIncidenceAndRangeExceptRetroReflection) {
  const LidarSpec spec;
  SurfacePoint asphalt;
  asphalt.material = Material::kAsphalt;
  SurfacePoint paint;
  paint.material = Material::kPaint;
  const double grazing = std::cos(80.0 / kRadToDeg);
  // Rough asphalt loses a fifth or more at grazing incidence, retro-reflective paint little.
  EXPECT_LT(ReturnIntensity(asphalt, grazing, 10.0, spec),
            0.85 * ReturnIntensity(asphalt, 1.0, 10.0, spec));
  EXPECT_GT(ReturnIntensity(paint, grazing, 10.0, spec),
            0.9 * ReturnIntensity(paint, 1.0, 10.0, spec));
  EXPECT_LT(ReturnIntensity(asphalt, 1.0, 80.0, spec), ReturnIntensity(asphalt, 1.0, 5.0, spec));
  // At the incidences a side LiDAR sees the road with, paint is about twice as bright.
  EXPECT_GT(ReturnIntensity(paint, 0.3, 8.0, spec), 1.6 * ReturnIntensity(asphalt, 0.3, 8.0, spec));
}

TEST(LidarModel, EachLaserHasItsOwnGainAndOffsetTheSameInEveryDrive) {
  LidarSpec spec;
  spec.name = "lidar_left";
  double low = 2.0, high = 0.0;
  for (std::size_t beam = 0; beam < spec.elevations_deg.size(); ++beam) {
    const double gain = LaserGain(spec, beam);
    EXPECT_GE(gain, 1.0 - spec.laser_gain_spread);
    EXPECT_LE(gain, 1.0 + spec.laser_gain_spread);
    EXPECT_LE(std::abs(LaserOffset(spec, beam)), spec.laser_offset_spread);
    EXPECT_EQ(gain, LaserGain(spec, beam));
    low = std::min(low, gain);
    high = std::max(high, gain);
  }
  // Sixteen lasers spread over most of the range: the road shows their streaks.
  EXPECT_GT(high - low, spec.laser_gain_spread);
  LidarSpec other = spec;
  other.name = "lidar_right";
  EXPECT_NE(LaserGain(spec, 3), LaserGain(other, 3));
  other.laser_gain_spread = 0.0;
  other.laser_offset_spread = 0.0;
  EXPECT_EQ(LaserGain(other, 3), 1.0);
  EXPECT_EQ(LaserOffset(other, 3), 0.0);
}

}  // namespace
}  // namespace roadcalib::sim
