#include "calib/app/simulate_command.h"

#include <fmt/core.h>

#include <memory>
#include <string>

#include "calib/app/terminal_progress.h"
#include "calib/app/transform_text.h"
#include "calib/io/output_folder.h"
#include "render/geometry/rigid_transform.h"
#include "render/sim/simulate.h"

namespace roadcalib::app {

void AddSimulateCommand(CLI::App* app) {
  auto options = std::make_shared<sim::SimulationOptions>();
  CLI::App* command = app->add_subcommand(
      "simulate", "Write a synthetic drive (stereo images, side LiDARs, odometry, ground truth)");
  command
      ->add_option("--scene", options->scene_file,
                   "Scene file, e.g. assets/scenes/straight_crosswalk.yaml")
      ->required();
  command->add_option("--out", options->out_folder, "Drive folder to write")->required();
  command->add_option("--seed", options->seed, "Seed of noise and the initial guess offset")
      ->capture_default_str();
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
  command->add_option("--odometry-noise", options->odometry_noise.translation_sigma_m,
                      "Odometry position noise per sample, metres");
  command->add_option("--odometry-drift", options->odometry_noise.yaw_drift_deg_per_s,
                      "Odometry heading drift, degrees per second");
  command->add_flag("--overwrite", options->overwrite,
                    "Write into an --out that holds a drive or files roadcalib did not write (the "
                    "drive's files are replaced, those of a drive roadcalib wrote there before "
                    "removed, nothing else)");
  command->callback([options]() {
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
    fmt::print("ground truth   T_cam_vehicle {}\n", XyzRpyText(result.T_cam_vehicle));
    fmt::print("initial guess  T_cam_vehicle {}\n", XyzRpyText(result.initial_T_cam_vehicle));
    fmt::print("took           {:.1f} s\n", result.seconds);
  });
}

}  // namespace roadcalib::app
