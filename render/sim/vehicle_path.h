// The simulated vehicle's motion: it follows the road's centreline at a lateral offset (its
// lane) with a speed that changes gently, and pitches slightly with acceleration. Also the
// odometry the drive records: T_world_vehicle sampled at a fixed rate, optionally with noise
// and drift.
//
// Frame `vehicle`: x forward, y left, z up, origin on the road surface under the rear axle.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "calib/io/trajectory.h"
#include "render/sim/road_centerline.h"

namespace roadcalib::sim {

struct DriveProfile {
  double start_m = 5.0;          // arc length at t = 0
  double speed_mps = 10.0;       // mean speed along the centreline
  double speed_variation = 0.1;  // relative amplitude of the sinusoidal speed change
  double speed_period_s = 7.0;
  double lane_offset_m = -1.75;  // lateral offset of the path from the centreline
  double pitch_per_mps2 =
      0.004;  // body pitch (rad) per m/s^2 of acceleration, nose up when braking

  bool Check() const;
};

class VehiclePath {
 public:
  VehiclePath(const RoadCenterline& centerline, const DriveProfile& profile);

  double SpeedMps(double t_s) const;
  double ArcLengthM(double t_s) const;  // centreline s at time t
  Eigen::Isometry3d T_world_vehicle(double t_s) const;

 private:
  const RoadCenterline* centerline_;
  DriveProfile profile_;
};

// What the recorded odometry gets wrong. Two levels are named: an INS with GNSS (locally about
// 1-2 cm and 0.02 degree off, wandering slowly, no drift) and a LiDAR odometry (the same locally,
// plus 0.5 % drift in distance and heading).
struct OdometryNoise {
  double translation_sigma_m = 0.0;  // white noise per sample
  double yaw_sigma_deg = 0.0;        // white noise per sample
  double yaw_drift_deg_per_s = 0.0;  // accumulated heading error
  double scale_error = 0.0;          // relative error of the distance travelled
  // A slowly wandering error (a sum of sinusoids of 4-20 s periods per axis, this standard
  // deviation): the error of the GNSS fixes an INS follows.
  double wander_translation_m = 0.0;  // per axis x, y, z
  double wander_rotation_deg = 0.0;   // per axis roll, pitch, yaw

  static OdometryNoise Ins();
  static OdometryNoise LidarOdometry();
  bool Check() const;
  bool IsZero() const;
};

// Samples the path at rate_hz from 0 to end_s (inclusive of a sample at or after end_s);
// noise draws come from `seed` and the sample index.
Trajectory SampleOdometry(const VehiclePath& path, double end_s, double rate_hz,
                          const OdometryNoise& noise, std::uint64_t seed);

}  // namespace roadcalib::sim
