#include "render/sim/simulate.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "calib/io/native_drive.h"
#include "render/common/angles.h"
#include "render/common/elapsed.h"
#include "render/geometry/rigid_transform.h"
#include "render/sim/lidar_model.h"
#include "render/sim/sim_random.h"
#include "render/sim/sim_scene.h"

namespace roadcalib::sim {
namespace {

// Poses run this long past the last image so that every scan point and frame is covered.
constexpr double kPoseMarginS = 0.2;

struct ScanEvent {
  double t_s;
  std::size_t lidar;
  std::size_t index;  // of the scan within its LiDAR
};

std::string Text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// A record of how the drive was made, beside the manifest (loaders ignore it).
std::string SimulationRecord(const SimulationOptions& o, const SceneDescription& scene) {
  std::ostringstream out;
  out << "# written by roadcalib simulate\n"
      << "scene: " << scene.name << "\n"
      << "scene_file: " << o.scene_file.filename().string() << "\n"
      << "seed: " << o.seed << "\n"
      << "duration_s: " << Text(o.duration_s) << "\n"
      << "image_scale: " << Text(o.image_scale) << "\n"
      << "start_m: " << Text(o.start_m) << "\n"
      << "speed_mps: " << Text(o.speed_mps) << "\n"
      << "motion_distortion: " << (o.motion_distortion ? "true" : "false") << "\n"
      << "traffic: " << scene.traffic.size() << " cars\n"
      << "odometry_noise: " << (o.odometry_noise.IsZero() ? "none" : "on") << "\n"
      << "odometry_wander: " << Text(o.odometry_noise.wander_translation_m) << " m, "
      << Text(o.odometry_noise.wander_rotation_deg) << " deg\n"
      << "odometry_drift: " << Text(o.odometry_noise.scale_error) << " of the distance, "
      << Text(o.odometry_noise.yaw_drift_deg_per_s) << " deg/s\n"
      << "exposure_variation: " << Text(o.look.exposure_variation) << "\n"
      << "vignetting: " << Text(o.look.vignetting) << "\n";
  return out.str();
}

}  // namespace

std::string SimulationOptions::Problem() const {
  if (scene_file.empty()) return "scene file: none given";
  if (out_folder.empty()) return "output folder: none given";
  if (!(duration_s >= 0.2 && duration_s <= 120.0)) return "duration must lie in [0.2, 120] s";
  if (!(image_scale >= 0.1 && image_scale <= 2.0)) return "image scale must lie in [0.1, 2]";
  if (!(start_m >= 0.0)) return "start must be >= 0 m";
  if (!(speed_mps > 0.5 && speed_mps <= 40.0)) return "speed must lie in (0.5, 40] m/s";
  if (!(speed_variation >= 0.0 && speed_variation < 0.5))
    return "speed variation must lie in [0, 0.5)";
  if (!(frame_rate_hz > 0.0 && frame_rate_hz <= 60.0)) return "frame rate must lie in (0, 60] Hz";
  if (!(odometry_rate_hz >= frame_rate_hz && odometry_rate_hz <= 1000.0)) {
    return "odometry rate must lie in [frame rate, 1000] Hz";
  }
  if (!(guess_translation_m >= 0.0 && guess_rotation_deg >= 0.0 && guess_rotation_deg < 45.0)) {
    return "initial guess offsets must be >= 0 (rotation < 45 deg)";
  }
  if (!odometry_noise.Check()) return "odometry noise: sigmas must be >= 0, |scale error| < 0.5";
  if (!look.Check()) return "camera look options out of range";
  return rig.Problem();
}

void MakeIdeal(SimulationOptions* options) {
  options->traffic = false;
  options->odometry_noise = OdometryNoise();
  options->look.exposure_variation = 0.0;
  options->look.vignetting = 0.0;
  for (LidarSpec& lidar : options->rig.lidars) {
    lidar.laser_gain_spread = 0.0;
    lidar.laser_offset_spread = 0.0;
  }
}

Eigen::Isometry3d PerturbedGuess(const Eigen::Isometry3d& T_cam_vehicle, std::uint64_t seed,
                                 double translation_m, double rotation_deg) {
  Vector6d delta;
  for (int i = 0; i < 6; ++i) {
    const double bound = i < 3 ? translation_m : rotation_deg * kDegToRad;
    delta[i] = UniformIn(HashKey(seed, 0x6E55, static_cast<std::uint64_t>(i)), -bound, bound);
  }
  const Eigen::Isometry3d T_vehicle_cam = T_cam_vehicle.inverse();
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  guess.linear() = RotationFromRpy(delta[3], delta[4], delta[5]) * T_vehicle_cam.linear();
  guess.translation() = T_vehicle_cam.translation() + delta.head<3>();
  return guess.inverse();
}

SimulationResult Simulate(const SimulationOptions& options, const ProgressCallback& progress) {
  const auto started = SteadyClock::now();
  if (const std::string problem = options.Problem(); !problem.empty()) {
    throw std::invalid_argument("simulation options: " + problem);
  }
  // 1. The world.
  ReportProgress(progress, "building the scene", 0, 1);
  SceneDescription loaded = LoadSceneDescription(options.scene_file);
  if (!options.traffic) loaded.traffic.clear();
  SimScene scene(std::move(loaded));
  const SceneDescription& description = scene.description();
  ReportProgress(progress, "building the scene", 1, 1);

  // 2. The rig and the motion.
  SimRig rig = options.rig;
  if (options.rear_2d_lidar) rig.lidars.push_back(SimRig::Rear2dLidar());
  const PinholeCamera camera = rig.camera.Scaled(options.image_scale);
  DriveProfile profile;
  profile.start_m = options.start_m;
  profile.speed_mps = options.speed_mps;
  profile.speed_variation = options.speed_variation;
  profile.lane_offset_m = description.drive_offset_m;
  const VehiclePath path(scene.centerline(), profile);
  const double end_s = options.duration_s + kPoseMarginS;
  if (path.ArcLengthM(end_s) > description.LengthM()) {
    throw std::invalid_argument("a drive of " + Text(options.duration_s) + " s from " +
                                Text(options.start_m) + " m at " + Text(options.speed_mps) +
                                " m/s runs past the end of scene '" + description.name + "' (" +
                                Text(description.LengthM()) + " m): shorten the duration");
  }
  const PoseAt pose_at = [&path](double t) { return path.T_world_vehicle(t); };
  const Eigen::Isometry3d T_cam_vehicle = rig.T_cam_vehicle();
  const Eigen::Isometry3d T_vehicle_cam = T_cam_vehicle.inverse();

  // 3. The drive's description: sensors, truth and the perturbed initial guess.
  Drive drive;
  drive.name = description.name;
  drive.camera_name = "cam_left";
  drive.partner_name = "cam_right";
  drive.stereo.camera = camera;
  drive.stereo.partner_x_m = rig.baseline_m;
  for (const LidarSpec& lidar : rig.lidars)
    drive.lidars.push_back({lidar.name, lidar.T_vehicle_lidar});
  drive.ground_truth_T_cam_vehicle = T_cam_vehicle;
  drive.initial_T_cam_vehicle = PerturbedGuess(
      T_cam_vehicle, options.seed, options.guess_translation_m, options.guess_rotation_deg);
  drive.initial_guess_source = "simulator: ground truth moved by a random offset (seed " +
                               std::to_string(options.seed) + ", up to " +
                               Text(options.guess_translation_m) + " m and " +
                               Text(options.guess_rotation_deg) + " deg per axis)";
  NativeDriveWriter writer(options.out_folder, drive, options.overwrite);

  // 4. Stereo frames with their truth masks.
  SimulationResult result;
  result.frames =
      static_cast<int>(std::floor(options.duration_s * options.frame_rate_hz - 1e-9)) + 1;
  const Eigen::Isometry3d T_cam_partner(Eigen::Translation3d(rig.baseline_m, 0.0, 0.0));
  for (int k = 0; k < result.frames; ++k) {
    ReportProgress(progress, "rendering images", static_cast<std::size_t>(k),
                   static_cast<std::size_t>(result.frames));
    const double t = k / options.frame_rate_hz;
    const Eigen::Isometry3d T_world_cam = path.T_world_vehicle(t) * T_vehicle_cam;
    const std::uint64_t key = HashKey(options.seed, 0xCA3, static_cast<std::uint64_t>(k));
    const CameraImages left =
        RenderCamera(scene, camera, T_world_cam, t, options.look,
                     ExposureFactor(options.look, options.seed, k, 0), HashKey(key, 0));
    const CameraImages right =
        RenderCamera(scene, camera, T_world_cam * T_cam_partner, t, options.look,
                     ExposureFactor(options.look, options.seed, k, 1), HashKey(key, 1));
    writer.AddFrame(k, t, left.image, right.image);
    writer.AddTruthImage("road_mask", k, left.road_mask);
    writer.AddTruthImage("paint_mask", k, left.paint_mask);
  }
  ReportProgress(progress, "rendering images", static_cast<std::size_t>(result.frames),
                 static_cast<std::size_t>(result.frames));

  // 5. LiDAR revolutions, staggered between sensors, written in time order.
  std::vector<ScanEvent> events;
  for (std::size_t i = 0; i < rig.lidars.size(); ++i) {
    const double period = 1.0 / rig.lidars[i].rate_hz;
    const double phase =
        period * 0.5 * static_cast<double>(i) / static_cast<double>(rig.lidars.size());
    for (std::size_t k = 0;; ++k) {
      const double t = phase + static_cast<double>(k) * period;
      if (t + period > options.duration_s + 1e-9) break;
      events.push_back({t, i, k});
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const ScanEvent& a, const ScanEvent& b) { return a.t_s < b.t_s; });
  for (std::size_t e = 0; e < events.size(); ++e) {
    ReportProgress(progress, "simulating LiDAR scans", e, events.size());
    const ScanEvent& event = events[e];
    const LidarScan scan = SimulateScan(scene, rig.lidars[event.lidar], rig.body, pose_at,
                                        event.t_s, options.motion_distortion,
                                        HashKey(options.seed, 0x11D, event.lidar, event.index));
    result.points += scan.size();
    writer.AddScan(event.lidar, event.t_s, scan);
  }
  ReportProgress(progress, "simulating LiDAR scans", events.size(), events.size());
  result.scans = events.size();

  // 6. Odometry, then the folder moves into place.
  const Trajectory odometry =
      SampleOdometry(path, end_s, options.odometry_rate_hz, options.odometry_noise, options.seed);
  writer.SetTrajectory(odometry);
  ReportProgress(progress, "writing the drive", 0, 1);
  writer.AddSideFile("simulation.yaml", SimulationRecord(options, description));
  result.folder = writer.Finish();
  ReportProgress(progress, "writing the drive", 1, 1);

  result.scene_name = description.name;
  result.traffic_cars = description.traffic.size();
  result.image_width = camera.width;
  result.image_height = camera.height;
  result.path_length_m = path.ArcLengthM(options.duration_s) - path.ArcLengthM(0.0);
  result.T_cam_vehicle = T_cam_vehicle;
  result.initial_T_cam_vehicle = drive.initial_T_cam_vehicle;
  result.seconds =
      SecondsSince(started);
  return result;
}

}  // namespace roadcalib::sim
