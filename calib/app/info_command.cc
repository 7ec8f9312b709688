#include "calib/app/info_command.h"

#include <fmt/core.h>

#include <memory>
#include <string>

#include "calib/app/drive_options.h"
#include "calib/app/terminal_progress.h"
#include "calib/app/transform_text.h"
#include "calib/io/drive_summary.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib::app {
namespace {

void PrintMatrix(const std::string& indent, const Eigen::Isometry3d& T) {
  const Eigen::Matrix4d& M = T.matrix();
  for (int r = 0; r < 4; ++r) {
    fmt::print("{}[{:11.7f} {:11.7f} {:11.7f} {:11.7f}]\n", indent, M(r, 0), M(r, 1), M(r, 2),
               M(r, 3));
  }
}

void PrintInfo(const Drive& drive, const DriveSummary& summary) {
  const PinholeCamera& camera = drive.stereo.camera;
  fmt::print("drive          {}\n", drive.name);
  fmt::print("format         {} at {}\n", ToString(drive.format), drive.source.string());
  fmt::print("camera         {} {}x{} px, fx {:.3f} fy {:.3f} cx {:.3f} cy {:.3f}\n",
             drive.camera_name, camera.width, camera.height, camera.fx, camera.fy, camera.cx,
             camera.cy);
  fmt::print("stereo         partner {} on the {}, baseline {:.4f} m\n", drive.partner_name,
             drive.stereo.PartnerIsRight() ? "right" : "left", drive.stereo.BaselineM());
  fmt::print("lidars         {}{}\n", drive.lidars.size(),
             drive.lidar_azimuth_deg
                 ? fmt::format(", azimuth crop {} deg", drive.lidar_azimuth_deg->ToString())
                 : std::string());
  for (std::size_t i = 0; i < drive.lidars.size(); ++i) {
    const LidarSummary& lidar = summary.lidars[i];
    fmt::print("  {:<12} T_vehicle_lidar {}\n", drive.lidars[i].name,
               XyzRpyText(drive.lidars[i].T_vehicle_lidar));
    fmt::print("  {:<12} {} scans, points per scan {} min / {:.0f} mean / {} max, {}\n", "",
               lidar.scans, lidar.min_points, lidar.mean_points, lidar.max_points,
               lidar.point_time ? "with per-point time" : "no per-point time");
  }
  fmt::print("frames         {} stereo frames (numbers {} to {}), {} scans\n", summary.frames,
             drive.frames.front().frame_index, drive.frames.back().frame_index, summary.scans);
  fmt::print("time span      {:.3f} s (from {:.3f} to {:.3f} s)\n",
             summary.end_time_s - summary.start_time_s, summary.start_time_s, summary.end_time_s);
  fmt::print("path length    {:.2f} m\n", summary.path_length_m);
  fmt::print("poses          {} samples over {:.3f} s from {}\n", drive.trajectory.size(),
             drive.trajectory.EndTime() - drive.trajectory.StartTime(),
             drive.trajectory_file.string());
  fmt::print("initial guess  T_cam_vehicle {}\n", XyzRpyText(drive.initial_T_cam_vehicle));
  fmt::print("               from {}\n", drive.initial_guess_source);
  if (!drive.ground_truth_T_cam_vehicle) {
    fmt::print("ground truth   none\n");
    return;
  }
  const Eigen::Isometry3d& T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
  fmt::print("ground truth   T_cam_vehicle {}\n", XyzRpyText(T_cam_vehicle));
  fmt::print("               T_vehicle_cam {}\n", XyzRpyText(T_cam_vehicle.inverse()));
  for (std::size_t i = 0; i < drive.lidars.size(); ++i) {
    fmt::print("               T_cam_lidar ({}):\n", drive.lidars[i].name);
    PrintMatrix("                 ", drive.T_cam_lidar(i, T_cam_vehicle));
  }
}

}  // namespace

void AddInfoCommand(CLI::App* app) {
  auto arguments = std::make_shared<DriveArguments>();
  CLI::App* command =
      app->add_subcommand("info", "Print a drive's sensors, frames, time span, path and truth");
  AddDriveArguments(command, arguments.get());
  command->callback([arguments]() {
    const Drive drive = LoadDriveFromArguments(*arguments);
    TerminalProgress progress;
    const DriveSummary summary = SummarizeDrive(drive, progress.Callback());
    progress.Finish();
    PrintInfo(drive, summary);
  });
}

}  // namespace roadcalib::app
