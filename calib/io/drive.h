// The Drive: everything a calibration reads from a recording, whatever its on-disk format.
// Scans and images stay on disk and are read on demand (a drive does not fit in memory).
//
// Frames (ARCHITECTURE.md): `world` (odometry's fixed frame), `vehicle` (odometry's body frame),
// `lidar_i`, `cam` (the calibrated rectified camera: x right, y down, z forward).
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calib/io/lidar_scan.h"
#include "calib/io/scan_file.h"
#include "calib/io/trajectory.h"
#include "render/camera/stereo_rig.h"

namespace roadcalib {

enum class DriveFormat { kNative, kKittiRaw, kKittiOdometry };
std::string ToString(DriveFormat format);

struct LidarSensor {
  std::string name;
  Eigen::Isometry3d T_vehicle_lidar = Eigen::Isometry3d::Identity();
};

struct ScanRecord {
  int frame_index = 0;          // the drive's own numbering (KITTI: the file number)
  std::size_t lidar_index = 0;  // into Drive::lidars
  double timestamp_s = 0.0;     // seconds; per-point times are offsets from it
  std::filesystem::path file;
  ScanFileFormat format = ScanFileFormat::kBinXyzi;
  // > 0 when the file has no per-point time but the sensor spun once in this period around the
  // timestamp (KITTI): LoadScan then gives each point its time from its azimuth.
  double sweep_period_s = 0.0;
  // Added to every point's elevation angle as LoadScan reads it (CorrectElevation).
  double elevation_correction_deg = 0.0;
};

// One rectified stereo pair.
struct StereoFrame {
  int frame_index = 0;
  double timestamp_s = 0.0;
  std::filesystem::path image;          // the calibrated camera's image
  std::filesystem::path partner_image;  // the other camera of the pair
};

struct Drive {
  std::string name;
  std::filesystem::path source;  // the folder it was loaded from
  DriveFormat format = DriveFormat::kNative;

  std::string camera_name;   // the calibrated camera
  std::string partner_name;  // the other camera of the rectified pair
  StereoRig stereo;
  std::vector<LidarSensor> lidars;

  std::vector<StereoFrame> frames;  // strictly increasing in time
  std::vector<ScanRecord> scans;    // increasing in time
  Trajectory trajectory;            // T_world_vehicle(t)
  std::filesystem::path trajectory_file;

  Eigen::Isometry3d initial_T_cam_vehicle = Eigen::Isometry3d::Identity();
  std::string initial_guess_source;  // where the initial guess came from, for the report
  std::optional<Eigen::Isometry3d> ground_truth_T_cam_vehicle;

  std::optional<AzimuthRange> lidar_azimuth_deg;  // applied to every scan LoadScan returns

  // Reads a scan (throws InputError for a missing or truncated file) and applies the azimuth crop.
  LidarScan LoadScan(const ScanRecord& record) const;
  // Reads a frame's image (or its partner's) as 8-bit grey; throws InputError when the file is
  // missing or unreadable, or its size differs from the camera model's.
  cv::Mat LoadImage(const StereoFrame& frame, bool partner = false) const;

  // T_cam_lidar of LiDAR `lidar_index` for a given T_cam_vehicle (what KITTI publishes).
  Eigen::Isometry3d T_cam_lidar(std::size_t lidar_index,
                                const Eigen::Isometry3d& T_cam_vehicle) const;
};

// Frames the user asked for: the drive's frame numbers in [first, last), as in a slice.
struct FrameRange {
  int first = 0;
  int last = -1;  // exclusive; -1 means to the end

  bool Contains(int frame_index) const;
  // Parses "A:B", "A:" or ":B"; throws std::invalid_argument naming the text when malformed.
  static FrameRange Parse(const std::string& text);
  std::string ToString() const;
};

// Keeps the frames inside `range`; throws InputError (naming the drive folder) when none is
// left. Scans are all kept: the road an image sees is mapped by scans taken before and after it,
// and the local map picks them by distance (calib/map).
void SelectFrames(const FrameRange& range, Drive* drive);

// Checks what every loader must guarantee: at least one frame and one scan, frames in time
// order, a valid camera model, and poses that cover every frame and scan. Throws InputError
// naming the offending file.
void ValidateDrive(const Drive& drive);

}  // namespace roadcalib
