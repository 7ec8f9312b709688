#include "calib/app/simulate_command.h"

#include <fmt/core.h>

#include <memory>
#include <optional>
#include <string>

#include "calib/app/cli_checks.h"
#include "calib/app/terminal_progress.h"
#include "calib/app/transform_text.h"
#include "calib/io/output_folder.h"
#include "render/geometry/rigid_transform.h"
#include "render/sim/simulate.h"

namespace roadcalib::app {

namespace {

// What the command line says of the odometry and the sensors, applied once it is parsed.
struct SensorArguments {
  std::optional<std::string> odometry;  // unset: ins, or none with --ideal
  std::optional<double> odometry_noise_m;
  std::optional<double> odometry_drift_deg_per_s;
  bool ideal = false;
};

void ApplySensorArguments(const SensorArguments& a, sim::SimulationOptions* options) {
  if (a.ideal) sim::MakeIdeal(options);
  if (a.odometry == "none") options->odometry_noise = sim::OdometryNoise();
  if (a.odometry == "ins") options->odometry_noise = sim::OdometryNoise::Ins();
  if (a.odometry == "lidar-odometry") options->odometry_noise = sim::OdometryNoise::LidarOdometry();
  if (a.odometry_noise_m) options->odometry_noise.translation_sigma_m = *a.odometry_noise_m;
  if (a.odometry_drift_deg_per_s) {
    options->odometry_noise.yaw_drift_deg_per_s = *a.odometry_drift_deg_per_s;
  }
}

}  // namespace

void AddSimulateCommand(CLI::App* app) {
  auto options = std::make_shared<sim::SimulationOptions>();
  auto sensors = std::make_shared<SensorArguments>();
  CLI::App* command = app->add_subcommand(
      "simulate", "Write a synthetic drive (stereo images, side LiDARs, odometry, ground truth)");
  command
      ->add_option("--scene", options->scene_file,
                   "Scene file, e.g. assets/scenes/straight_crosswalk.yaml")
      ->required();
  command->add_option("--out", options->out_folder, "Drive folder to write")->required();
  command->add_option("--seed", options->seed, "Seed of noise and the initial guess offset")
      ->check(Seed())->capture_default_str();
  command->add_option("--duration", options->duration_s, "Length of the drive, seconds")
      ->capture_default_str();
  command
      ->add_option("--image-scale", options->image_scale, "Scale of the 1280x560 image resolution")
      ->capture_default_str();
  command->add_option("--start", options->start_m, "Where on the road the drive starts, metres")
      ->capture_default_str();
  command->add_option("--speed", options->speed_mps, "Mean speed, m/s")->capture_default_str();
  command->add_flag("--no-motion-distortion", "Take every point of a scan at its timestamp")
      ->each([options](const std::string&) { options->motion_distortion = false; });
  command->add_flag("--rear-2d-lidar", options->rear_2d_lidar,
                    "Add a backward-facing 2D LiDAR on the rear bumper");
  command
      ->add_option("--odometry", sensors->odometry,
                   "The recorded odometry's error: none, ins (GNSS/INS: 1-2 cm and 0.02 deg "
                   "locally; the default unless --ideal) or lidar-odometry (the same plus 0.5 % "
                   "drift)")
      ->check(CLI::IsMember({"none", "ins", "lidar-odometry"}));
  command->add_option("--odometry-noise", sensors->odometry_noise_m,
                      "Odometry white position noise per sample, metres (on top of --odometry)");
  command->add_option("--odometry-drift", sensors->odometry_drift_deg_per_s,
                      "Odometry heading drift, degrees per second (on top of --odometry)");
  command->add_flag("--ideal", sensors->ideal,
                    "No traffic, every laser with the same gain, exact odometry (unless "
                    "--odometry says otherwise), fixed exposure, no vignetting");
  command->add_flag("--overwrite", options->overwrite,
                    "Write into an --out that holds a drive or files roadcalib did not write (the "
                    "drive's files are replaced, those of a drive roadcalib wrote there before "
                    "removed, nothing else)");
  command->callback([options, sensors]() {
    ApplySensorArguments(*sensors, options.get());
    {
      // The output folder checked before any work (docs/output-rule.md): refused, unwritable or
      // in use, the command stops here. The drive writer opens it again, and locks it, to write.
      OutputFolderOptions rule;
      rule.command = "simulate";
      rule.overwrite = options->overwrite;
      const OutputFolder check(options->out_folder, rule);
    }
    TerminalProgress progress;
    const sim::SimulationResult result = sim::Simulate(*options, progress.Callback());
    progress.Finish();
    fmt::print("wrote drive    {}\n", result.folder.string());
    fmt::print("scene          {}\n", result.scene_name);
    fmt::print("frames         {} stereo pairs of {}x{} px (with road_mask and paint_mask truth)\n",
               result.frames, result.image_width, result.image_height);
    fmt::print("scans          {} scans, {} points\n", result.scans, result.points);
    fmt::print("path length    {:.2f} m\n", result.path_length_m);
    fmt::print("traffic        {} moving cars\n", result.traffic_cars);
    const sim::OdometryNoise& noise = options->odometry_noise;
    if (noise.IsZero()) {
      fmt::print("odometry       exact\n");
    } else {
      fmt::print("odometry       wander {:g} m and {:g} deg, drift {:g} of the distance and {:g} deg/s\n",
                 noise.wander_translation_m, noise.wander_rotation_deg, noise.scale_error,
                 noise.yaw_drift_deg_per_s);
    }
    fmt::print("ground truth   T_cam_vehicle {}\n", XyzRpyText(result.T_cam_vehicle));
    fmt::print("initial guess  T_cam_vehicle {}\n", XyzRpyText(result.initial_T_cam_vehicle));
    fmt::print("took           {:.1f} s\n", result.seconds);
  });
}

}  // namespace roadcalib::app
