// The loader options every `roadcalib` subcommand that reads a drive accepts.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "calib/io/drive.h"
#include "calib/io/drive_load_options.h"

namespace roadcalib::app {

struct DriveArguments {
  std::string folder;
  std::string format = "auto";
  int camera = 0;
  std::string frames;         // "A:B", empty for all
  std::string lidar_azimuth;  // "MIN:MAX", empty for no crop
  std::string poses;          // KITTI odometry poses file
  double kitti_elevation_correction_deg = 0.0;
  std::string kitti_oxts_positions = OxtsPositionsName(DriveLoadOptions{}.oxts_positions);
};

// Adds DRIVE and --format, --camera, --frames, --lidar-azimuth, --poses,
// --kitti-elevation-correction and --kitti-oxts-positions to `command`.
void AddDriveArguments(CLI::App* command, DriveArguments* arguments);

// Adds --kitti-elevation-correction and --kitti-oxts-positions alone (for commands that name the
// drive another way).
void AddKittiArguments(CLI::App* command, DriveArguments* arguments);

// Loads the drive the arguments describe; throws InputError or std::invalid_argument.
Drive LoadDriveFromArguments(const DriveArguments& arguments);

// The same drive with the other camera of the calibrated camera's rectified pair as the
// calibrated one (native 0 <-> 1, KITTI 0 <-> 1 and 2 <-> 3).
Drive LoadPartnerDrive(const DriveArguments& arguments, const Drive& drive);

}  // namespace roadcalib::app
