#include "render/sim/vehicle_path.h"

#include <cmath>
#include <vector>

#include "render/geometry/rigid_transform.h"
#include "render/sim/sim_random.h"

namespace roadcalib::sim {

bool DriveProfile::Check() const {
  return start_m >= 0.0 && speed_mps > 0.0 && speed_mps < 40.0 && speed_variation >= 0.0 &&
         speed_variation < 0.5 && speed_period_s > 0.0 && std::isfinite(lane_offset_m);
}

VehiclePath::VehiclePath(const RoadCenterline& centerline, const DriveProfile& profile)
    : centerline_(&centerline), profile_(profile) {}

double VehiclePath::SpeedMps(double t_s) const {
  const double w = 2.0 * M_PI / profile_.speed_period_s;
  return profile_.speed_mps * (1.0 + profile_.speed_variation * std::sin(w * t_s));
}

double VehiclePath::ArcLengthM(double t_s) const {
  const double w = 2.0 * M_PI / profile_.speed_period_s;
  return profile_.start_m +
         profile_.speed_mps * (t_s + profile_.speed_variation * (1.0 - std::cos(w * t_s)) / w);
}

Eigen::Isometry3d VehiclePath::T_world_vehicle(double t_s) const {
  const double s = ArcLengthM(t_s);
  const Eigen::Vector2d p = centerline_->ToWorld(s, profile_.lane_offset_m);
  const double w = 2.0 * M_PI / profile_.speed_period_s;
  const double acceleration = profile_.speed_mps * profile_.speed_variation * w * std::cos(w * t_s);
  // Positive pitch (about y, left) lowers the nose: braking (negative acceleration) does that.
  const double pitch = -profile_.pitch_per_mps2 * acceleration;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = RotationFromRpy(0.0, pitch, centerline_->Heading(s));
  T.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return T;
}

OdometryNoise OdometryNoise::Ins() {
  OdometryNoise noise;
  noise.translation_sigma_m = 0.002;
  noise.wander_translation_m = 0.012;
  noise.wander_rotation_deg = 0.02;
  return noise;
}

OdometryNoise OdometryNoise::LidarOdometry() {
  OdometryNoise noise = Ins();
  noise.scale_error = 0.005;
  noise.yaw_drift_deg_per_s = 0.03;  // 0.003 deg/m, about 0.5 % of the distance sideways, at 10 m/s
  return noise;
}

bool OdometryNoise::Check() const {
  return translation_sigma_m >= 0 && yaw_sigma_deg >= 0 && std::isfinite(yaw_drift_deg_per_s) &&
         std::abs(scale_error) < 0.5 && wander_translation_m >= 0 && wander_rotation_deg >= 0;
}

bool OdometryNoise::IsZero() const {
  return translation_sigma_m == 0 && yaw_sigma_deg == 0 && yaw_drift_deg_per_s == 0 &&
         scale_error == 0 && wander_translation_m == 0 && wander_rotation_deg == 0;
}

namespace {

// A smooth zero-mean error of standard deviation sigma at time t: three sinusoids of periods
// within 4-20 s and random phases, each drawn from `key`. The GNSS fixes an INS leans on err
// alike for seconds to tens of seconds (multipath, satellite geometry); two poses 2 s apart then
// differ by about 1.2 sigma.
double Wander(double sigma, double t, std::uint64_t key) {
  if (sigma == 0.0) return 0.0;
  constexpr int kWaves = 3;
  double sum = 0.0;
  for (int i = 0; i < kWaves; ++i) {
    const auto w = static_cast<std::uint64_t>(i);
    const double period = UniformIn(HashKey(key, w, 1), 4.0, 20.0);
    const double phase = UniformIn(HashKey(key, w, 2), 0.0, 2.0 * M_PI);
    sum += std::sin(2.0 * M_PI * t / period + phase);
  }
  // Each sinusoid has variance 1/2.
  return sigma * sum / std::sqrt(0.5 * kWaves);
}

}  // namespace

Trajectory SampleOdometry(const VehiclePath& path, double end_s, double rate_hz,
                          const OdometryNoise& noise, std::uint64_t seed) {
  const auto count = static_cast<std::size_t>(std::ceil(end_s * rate_hz)) + 1;
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  const Eigen::Isometry3d T_world_start = path.T_world_vehicle(0.0);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    Eigen::Isometry3d T = path.T_world_vehicle(t);
    if (!noise.IsZero()) {
      // Drift: the path relative to its start, scaled and turned by an error growing with time.
      Eigen::Isometry3d T_start_vehicle = T_world_start.inverse() * T;
      T_start_vehicle.translation() *= 1.0 + noise.scale_error;
      const double drift = noise.yaw_drift_deg_per_s * t * M_PI / 180.0;
      T_start_vehicle =
          Eigen::Isometry3d(Eigen::AngleAxisd(drift, Eigen::Vector3d::UnitZ())) * T_start_vehicle;
      const std::uint64_t key = HashKey(seed, 0x0D0, k);
      Vector6d jitter = Vector6d::Zero();
      for (int i = 0; i < 3; ++i) {
        jitter[i] =
            noise.translation_sigma_m * Gaussian(HashKey(key, static_cast<std::uint64_t>(i)));
      }
      jitter[5] = noise.yaw_sigma_deg * M_PI / 180.0 * Gaussian(HashKey(key, 5));
      for (int i = 0; i < 6; ++i) {
        const double sigma =
            i < 3 ? noise.wander_translation_m : noise.wander_rotation_deg * M_PI / 180.0;
        jitter[i] += Wander(sigma, t, HashKey(seed, 0x3A1, static_cast<std::uint64_t>(i)));
      }
      T = T_world_start * T_start_vehicle * FromXyzRpy(jitter);
    }
    times.push_back(t);
    poses.push_back(T);
  }
  return Trajectory(std::move(times), std::move(poses));
}

}  // namespace roadcalib::sim
