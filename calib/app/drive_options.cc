#include "calib/app/drive_options.h"

#include "calib/io/load_drive.h"

namespace roadcalib::app {

void AddDriveArguments(CLI::App* command, DriveArguments* arguments) {
  command->add_option("DRIVE", arguments->folder,
                      "drive folder: native (drive.yaml), KITTI raw *_sync, or a KITTI odometry "
                      "sequences/NN")
      ->required();
  command->add_option("--format", arguments->format, "auto | native | kitti-raw | kitti-odometry")
      ->capture_default_str();
  command->add_option("--camera", arguments->camera,
                      "calibrated camera: KITTI 0-3, native 0 (manifest camera) or 1 (its partner)")
      ->capture_default_str();
  command->add_option("--frames", arguments->frames,
                      "frame numbers A:B (B excluded, either may be left out)");
  command->add_option("--lidar-azimuth", arguments->lidar_azimuth,
                      "keep LiDAR points whose azimuth (degrees, LiDAR frame) runs counter-"
                      "clockwise from MIN to MAX, e.g. 90:270 for the rear half");
  command->add_option("--poses", arguments->poses, "KITTI odometry: the poses file (poses/NN.txt)");
  AddKittiArguments(command, arguments);
}

void AddKittiArguments(CLI::App* command, DriveArguments* arguments) {
  command->add_option("--kitti-elevation-correction", arguments->kitti_elevation_correction_deg,
                      "KITTI: degrees added to every scan point's elevation (0: the files as they "
                      "are; the literature finds its HDL-64E reads them 0.205 low)")
      ->capture_default_str();
  command->add_option("--kitti-oxts-positions", arguments->kitti_oxts_positions,
                      "KITTI raw: the trajectory's positions from the OXTS's GPS-blended "
                      "latitude, longitude and altitude (gps), from its body velocity integrated "
                      "with its attitude (velocity), or east and north from the velocity and the "
                      "height from the altitude (velocity-horizontal)")
      ->check(CLI::IsMember({"gps", "velocity", "velocity-horizontal"}))
      ->capture_default_str();
}

Drive LoadDriveFromArguments(const DriveArguments& arguments) {
  DriveLoadOptions options;
  options.camera = arguments.camera;
  if (!arguments.frames.empty()) options.frames = FrameRange::Parse(arguments.frames);
  if (!arguments.lidar_azimuth.empty()) {
    options.lidar_azimuth_deg = AzimuthRange::Parse(arguments.lidar_azimuth);
  }
  options.poses_file = arguments.poses;
  options.kitti_elevation_correction_deg = arguments.kitti_elevation_correction_deg;
  options.oxts_positions = ParseOxtsPositions(arguments.kitti_oxts_positions);
  return LoadDrive(arguments.folder, options, ParseDriveFormat(arguments.format));
}

Drive LoadPartnerDrive(const DriveArguments& arguments, const Drive& drive) {
  DriveArguments partner = arguments;
  partner.camera = drive.format == DriveFormat::kNative ? 1 - arguments.camera : arguments.camera ^ 1;
  return LoadDriveFromArguments(partner);
}

}  // namespace roadcalib::app
