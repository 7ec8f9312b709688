// `Simulate`: a synthetic drive with ground truth, written as a native drive folder.
//
// Recipe: load the scene file and build its world; drive the road with the rig; ray-trace the
// stereo pair at every image time (with road and paint masks as truth); ray-cast every LiDAR
// revolution while the vehicle moves; sample the odometry at 100 Hz; write it all through
// NativeDriveWriter with the true T_cam_vehicle as ground truth and, as the initial guess, the
// truth moved by a seeded random offset. Same options and seed, same bytes.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>

#include "render/common/progress.h"
#include "render/sim/camera_renderer.h"
#include "render/sim/sim_rig.h"
#include "render/sim/vehicle_path.h"

namespace roadcalib::sim {

struct SimulationOptions {
  std::filesystem::path scene_file;  // assets/scenes/NAME.yaml
  std::filesystem::path out_folder;  // the drive folder to write
  bool overwrite = false;            // replace an existing out_folder

  std::uint64_t seed = 1;    // sensor noise, the initial guess offset, odometry noise
  double duration_s = 8.0;   // of the drive (images span [0, duration))
  double image_scale = 1.0;  // of the rig camera's resolution (0.25: 320x140)
  double start_m = 5.0;      // arc length along the road where the drive starts
  double speed_mps = 10.0;   // mean speed; it varies by +-speed_variation
  double speed_variation = 0.1;
  double frame_rate_hz = 10.0;
  double odometry_rate_hz = 100.0;
  bool motion_distortion = true;     // false: every point of a scan taken at the scan's timestamp
  bool rear_2d_lidar = false;        // add the backward-facing 2D LiDAR to the rig
  double guess_translation_m = 0.3;  // initial guess offset bound per axis
  double guess_rotation_deg = 3.0;
  // The simulator is as hard as a real drive by default: the scene's traffic, each laser's own
  // gain, an INS's odometry error, auto-exposure and vignetting (MakeIdeal turns them all off).
  bool traffic = true;  // false: the scene's moving cars are left out
  OdometryNoise odometry_noise = OdometryNoise::Ins();
  SimRig rig;
  CameraLookOptions look;

  // Empty when usable, else what is wrong (naming the option).
  std::string Problem() const;
  bool Check() const { return Problem().empty(); }
};

// Turns off what makes the simulator as hard as a real drive: no traffic, every laser with the
// same response, the odometry exact, a fixed exposure, no vignetting. Sensor noise stays.
void MakeIdeal(SimulationOptions* options);

struct SimulationResult {
  std::filesystem::path folder;
  std::string scene_name;
  int frames = 0;
  std::size_t scans = 0;
  std::size_t points = 0;
  int image_width = 0;
  int image_height = 0;
  double path_length_m = 0.0;
  std::size_t traffic_cars = 0;  // moving cars in the drive
  Eigen::Isometry3d T_cam_vehicle = Eigen::Isometry3d::Identity();          // the truth
  Eigen::Isometry3d initial_T_cam_vehicle = Eigen::Isometry3d::Identity();  // the guess
  double seconds = 0.0;                                                     // wall time
};

// Throws std::invalid_argument for unusable options (Problem()), InputError for a bad scene
// file or an existing output folder.
SimulationResult Simulate(const SimulationOptions& options,
                          const ProgressCallback& progress = nullptr);

// The initial guess for `seed`: T_vehicle_cam's translation moved by up to translation_m per
// vehicle axis and its rotation turned by up to rotation_deg per vehicle roll/pitch/yaw.
Eigen::Isometry3d PerturbedGuess(const Eigen::Isometry3d& T_cam_vehicle, std::uint64_t seed,
                                 double translation_m, double rotation_deg);

}  // namespace roadcalib::sim
