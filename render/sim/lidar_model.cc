#include "render/sim/lidar_model.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "render/common/angles.h"
#include "render/sim/ray_box.h"
#include "render/sim/sim_random.h"

namespace roadcalib::sim {
namespace {

struct Return {
  bool valid = false;
  Eigen::Vector3f p_lidar;
  float intensity = 0.0f;
  float time_s = 0.0f;
};

}  // namespace

std::string LidarSpec::Problem() const {
  if (elevations_deg.empty()) return "LiDAR " + name + ": no beams";
  if (!(azimuth_step_deg > 0.0 && azimuth_step_deg <= 90.0)) {
    return "LiDAR " + name + ": azimuth step must lie in (0, 90] degrees";
  }
  if (!(rate_hz > 0.0)) return "LiDAR " + name + ": rate must be > 0 Hz";
  if (!(min_range_m > 0.0 && max_range_m > min_range_m)) {
    return "LiDAR " + name + ": need 0 < min_range_m < max_range_m";
  }
  if (range_noise_m < 0 || intensity_noise < 0 || dropout < 0 || dropout >= 1) {
    return "LiDAR " + name + ": noise must be >= 0 and dropout in [0, 1)";
  }
  if (!(laser_gain_spread >= 0.0 && laser_gain_spread < 1.0 && laser_offset_spread >= 0.0)) {
    return "LiDAR " + name + ": laser gain spread must lie in [0, 1), offset spread >= 0";
  }
  return {};
}

std::size_t LidarSpec::RaysPerScan() const {
  return elevations_deg.size() * static_cast<std::size_t>(std::lround(360.0 / azimuth_step_deg));
}

Eigen::Vector3d BeamDirection(const LidarSpec& spec, std::size_t beam, std::size_t step) {
  const double elevation = spec.elevations_deg[beam] * kDegToRad;
  const double azimuth = -static_cast<double>(step) * spec.azimuth_step_deg * kDegToRad;
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

bool BeamBlocked(const LidarSpec& spec, const VehicleBody& body,
                 const Eigen::Vector3d& direction_lidar) {
  const Eigen::Vector3d d_vehicle = spec.T_vehicle_lidar.linear() * direction_lidar;
  const double azimuth_deg = std::atan2(d_vehicle.y(), d_vehicle.x()) / kDegToRad;
  if (std::abs(azimuth_deg) < spec.blocked_half_angle_deg) return true;
  return RayBoxEntry(spec.T_vehicle_lidar.translation(), d_vehicle, body.min_vehicle,
                     body.max_vehicle, 0.0, 1e9)
      .has_value();
}

namespace {

std::uint64_t LaserKey(const LidarSpec& spec, std::size_t beam) {
  return HashKey(std::hash<std::string>{}(spec.name), 0x1A5, beam);
}

}  // namespace

double LaserGain(const LidarSpec& spec, std::size_t beam) {
  return 1.0 + spec.laser_gain_spread * UniformIn(HashKey(LaserKey(spec, beam), 1), -1.0, 1.0);
}

double LaserOffset(const LidarSpec& spec, std::size_t beam) {
  return spec.laser_offset_spread * UniformIn(HashKey(LaserKey(spec, beam), 2), -1.0, 1.0);
}

double ReturnIntensity(const SurfacePoint& surface, double cos_incidence, double range_m,
                       const LidarSpec& spec) {
  const double reflectivity = LidarReflectivity(surface);
  const double c = std::clamp(cos_incidence, 0.0, 1.0);
  // Retro-reflective paint sends light back along the beam whatever the incidence; rough
  // surfaces fall off with it, but far less than Lambert's cosine would (a KITTI road reads about
  // the same from 3 m to 25 m, where the incidence goes from 60 to 86 degrees).
  const double angular = IsRetroReflective(surface.material) ? 0.9 + 0.1 * c : 0.75 + 0.25 * c;
  const double range = 1.0 / (1.0 + std::pow(range_m / spec.range_falloff_m, 2.0));
  return reflectivity * angular * range;
}

LidarScan SimulateScan(const SimScene& scene, const LidarSpec& spec, const VehicleBody& body,
                       const PoseAt& T_world_vehicle, double t_start_s, bool motion_distortion,
                       std::uint64_t key) {
  const std::size_t beams = spec.elevations_deg.size();
  const auto steps = static_cast<std::size_t>(std::lround(360.0 / spec.azimuth_step_deg));
  const double period_s = 1.0 / spec.rate_hz;
  std::vector<Return> returns(beams * steps);
  std::vector<double> gain(beams), offset(beams);
  for (std::size_t beam = 0; beam < beams; ++beam) {
    gain[beam] = LaserGain(spec, beam);
    offset[beam] = LaserOffset(spec, beam);
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, steps, 64), [&](const tbb::blocked_range<std::size_t>& r) {
        EnableEmbreeFloatMode();
        for (std::size_t step = r.begin(); step < r.end(); ++step) {
          const double dt = motion_distortion
                                ? period_s * static_cast<double>(step) / static_cast<double>(steps)
                                : 0.0;
          const double t_fire = t_start_s + dt;
          const Eigen::Isometry3d T_world_lidar = T_world_vehicle(t_fire) * spec.T_vehicle_lidar;
          for (std::size_t beam = 0; beam < beams; ++beam) {
            const Eigen::Vector3d d_lidar = BeamDirection(spec, beam, step);
            if (BeamBlocked(spec, body, d_lidar)) continue;
            const Eigen::Vector3d d_world = T_world_lidar.linear() * d_lidar;
            const auto traced = scene.TraceAt(t_fire, T_world_lidar.translation(), d_world,
                                              spec.min_range_m, spec.max_range_m);
            if (!traced) continue;
            const std::uint64_t ray = HashKey(key, step, beam);
            const double cos_incidence = std::abs(traced->normal.dot(d_world));
            const double p_drop = spec.dropout + 0.5 * std::pow(1.0 - cos_incidence, 8.0);
            if (Uniform01(HashKey(ray, 1)) < p_drop) continue;
            const double range =
                traced->distance_m + spec.range_noise_m * Gaussian(HashKey(ray, 2));
            if (range < spec.min_range_m || range > spec.max_range_m) continue;
            const double intensity =
                gain[beam] * ReturnIntensity(traced->surface, cos_incidence, traced->distance_m,
                                             spec) +
                offset[beam] + spec.intensity_noise * Gaussian(HashKey(ray, 3));
            Return& out = returns[step * beams + beam];
            out.valid = true;
            out.p_lidar = (range * d_lidar).cast<float>();
            out.intensity = static_cast<float>(std::clamp(intensity, 0.0, 1.0));
            out.time_s = static_cast<float>(dt);
          }
        }
      });
  LidarScan scan;
  for (const Return& r : returns) {
    if (!r.valid) continue;
    scan.points_lidar.push_back(r.p_lidar);
    scan.intensity.push_back(r.intensity);
    scan.time_offset_s.push_back(r.time_s);
  }
  return scan;
}

}  // namespace roadcalib::sim
