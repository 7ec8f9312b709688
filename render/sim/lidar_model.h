// A spinning multi-beam LiDAR (by default the VLP-16 pattern: 16 beams over -15..+15 degrees,
// 0.2 degree azimuth steps, 10 Hz) ray-cast into the simulated world while the vehicle moves.
//
// Returns carry range noise, random dropouts (more at grazing incidence) and an intensity from
// the surface's LiDAR reflectivity with incidence-angle and range falloff plus noise, through
// each laser's own gain and offset (as no two lasers of a real multi-beam LiDAR agree). Every
// beam is traced at the instant it fires, so the traffic is where it was then. Points are
// in the LiDAR's own frame at the instant each was fired, with per-point time, so a moving
// vehicle distorts the scan as a real one does (unless motion distortion is turned off).
//
// Two things block rays before they leave: the vehicle body (a box in the vehicle frame) and
// the sensor's mount, a shield that occludes every direction whose vehicle-frame azimuth lies
// within `blocked_half_angle_deg` of straight ahead (the roof rack and mount occluding the
// forward sector). With the sensors behind the camera, this is what makes the LiDARs never see
// what the camera sees at the same instant.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "calib/io/lidar_scan.h"
#include "render/sim/sim_scene.h"

namespace roadcalib::sim {

struct LidarSpec {
  std::string name = "lidar";
  Eigen::Isometry3d T_vehicle_lidar = Eigen::Isometry3d::Identity();
  // Beam elevations in firing order, degrees (VLP-16 laser ids 0..15 by default).
  std::vector<double> elevations_deg = {-15, 1, -13, 3,  -11, 5,  -9, 7,
                                        -7,  9, -5,  11, -3,  13, -1, 15};
  double azimuth_step_deg = 0.2;
  double rate_hz = 10.0;
  double min_range_m = 0.5;
  double max_range_m = 100.0;
  double range_noise_m = 0.02;           // standard deviation
  double dropout = 0.02;                 // probability of a lost return at normal incidence
  double intensity_noise = 0.02;         // standard deviation, intensity units (0..1)
  double range_falloff_m = 60.0;         // intensity *= 1 / (1 + (range / this)^2)
  double blocked_half_angle_deg = 60.0;  // the mount's forward shield (see above)
  // Per-laser response: laser b returns gain_b * intensity + offset_b, gain_b drawn within
  // 1 +- laser_gain_spread and offset_b within +-laser_offset_spread (from the LiDAR's name and
  // the laser: the same sensor in every drive).
  double laser_gain_spread = 0.25;
  double laser_offset_spread = 0.01;

  // Empty when usable, else what is wrong.
  std::string Problem() const;
  std::size_t RaysPerScan() const;
};

// The vehicle body that hides rays aimed into it: a box in the vehicle frame.
struct VehicleBody {
  Eigen::Vector3d min_vehicle{-1.0, -0.95, 0.2};
  Eigen::Vector3d max_vehicle{3.8, 0.95, 1.6};
};

// Unit direction of beam `beam` at azimuth step `step`, in the LiDAR frame (azimuth 0 along
// +x, the head turning clockwise seen from above as a Velodyne's does).
Eigen::Vector3d BeamDirection(const LidarSpec& spec, std::size_t beam, std::size_t step);
// Whether the mount or the body blocks a ray leaving the LiDAR with that direction.
bool BeamBlocked(const LidarSpec& spec, const VehicleBody& body,
                 const Eigen::Vector3d& direction_lidar);

// T_world_vehicle at time t (seconds): the true motion the LiDAR samples.
using PoseAt = std::function<Eigen::Isometry3d(double t_s)>;

// One revolution starting at t_start_s. Random draws come from `key` and the ray index.
LidarScan SimulateScan(const SimScene& scene, const LidarSpec& spec, const VehicleBody& body,
                       const PoseAt& T_world_vehicle, double t_start_s, bool motion_distortion,
                       std::uint64_t key);

// Laser `beam`'s gain and offset (see LidarSpec).
double LaserGain(const LidarSpec& spec, std::size_t beam);
double LaserOffset(const LidarSpec& spec, std::size_t beam);

// The intensity model on its own (for tests): reflectivity, cosine of the incidence angle,
// range, before noise.
double ReturnIntensity(const SurfacePoint& surface, double cos_incidence, double range_m,
                       const LidarSpec& spec);

}  // namespace roadcalib::sim
