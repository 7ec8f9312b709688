#include "calib/io/drive.h"

#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "calib/io/input_error.h"
#include "calib/io/plausibility.h"

namespace roadcalib {
namespace {

std::string FormatTime(double t_s) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << t_s << " s";
  return text.str();
}

void CheckCovered(const Drive& drive, double t_s, const std::filesystem::path& what) {
  if (drive.trajectory.Covers(t_s)) return;
  throw InputError(drive.trajectory_file,
                   "poses (" + FormatTime(drive.trajectory.StartTime()) + " to " +
                       FormatTime(drive.trajectory.EndTime()) + ") do not cover " +
                       what.string() + " at " + FormatTime(t_s));
}

}  // namespace

std::string ToString(DriveFormat format) {
  switch (format) {
    case DriveFormat::kNative:
      return "native";
    case DriveFormat::kKittiRaw:
      return "kitti-raw";
    case DriveFormat::kKittiOdometry:
      return "kitti-odometry";
  }
  return "unknown";
}

LidarScan Drive::LoadScan(const ScanRecord& record) const {
  LidarScan scan = ReadScanFile(record.file, record.format);
  if (!scan.HasPointTime() && record.sweep_period_s > 0) {
    SynthesiseSweepTime(record.sweep_period_s, &scan);
  }
  if (record.elevation_correction_deg != 0.0) {
    CorrectElevation(record.elevation_correction_deg, &scan);
  }
  if (!scan.HasLaser()) AssignLasers(&scan);
  if (lidar_azimuth_deg) CropAzimuth(*lidar_azimuth_deg, &scan);
  return scan;
}

cv::Mat Drive::LoadImage(const StereoFrame& frame, bool partner) const {
  const std::filesystem::path& file = partner ? frame.partner_image : frame.image;
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "image file is missing");
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw InputError(file, "not a readable image");
  if (image.cols != stereo.camera.width || image.rows != stereo.camera.height) {
    throw InputError(file, "image is " + std::to_string(image.cols) + "x" +
                               std::to_string(image.rows) + " but the camera model is " +
                               std::to_string(stereo.camera.width) + "x" +
                               std::to_string(stereo.camera.height));
  }
  return image;
}

Eigen::Isometry3d Drive::T_cam_lidar(std::size_t lidar_index,
                                     const Eigen::Isometry3d& T_cam_vehicle) const {
  return T_cam_vehicle * lidars.at(lidar_index).T_vehicle_lidar;
}

bool FrameRange::Contains(int frame_index) const {
  return frame_index >= first && (last < 0 || frame_index < last);
}

FrameRange FrameRange::Parse(const std::string& text) {
  const auto colon = text.find(':');
  const auto parse_part = [&](const std::string& part, int fallback) {
    if (part.empty()) return fallback;
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(part, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != part.size() || value < 0) {
      throw std::invalid_argument("frame range '" + text +
                                  "' is not A:B with frame numbers A < B (B excluded)");
    }
    return value;
  };
  if (colon == std::string::npos) {
    throw std::invalid_argument("frame range '" + text + "' is not A:B (for example 0:10)");
  }
  FrameRange range;
  range.first = parse_part(text.substr(0, colon), 0);
  range.last = parse_part(text.substr(colon + 1), -1);
  if (range.last >= 0 && range.last <= range.first) {
    throw std::invalid_argument("frame range '" + text + "' is empty (B must exceed A)");
  }
  return range;
}

std::string FrameRange::ToString() const {
  return std::to_string(first) + ":" + (last < 0 ? std::string() : std::to_string(last));
}

void SelectFrames(const FrameRange& range, Drive* drive) {
  std::vector<StereoFrame> kept;
  for (const StereoFrame& frame : drive->frames) {
    if (range.Contains(frame.frame_index)) kept.push_back(frame);
  }
  if (kept.empty()) {
    throw InputError(drive->source, "no frame of the drive lies in the range " + range.ToString());
  }
  drive->frames = std::move(kept);
}

void ValidateDrive(const Drive& drive) {
  if (const std::string problem = drive.stereo.camera.Problem(); !problem.empty()) {
    throw InputError(drive.source, "camera " + drive.camera_name + ": " + problem);
  }
  if (drive.frames.empty()) throw InputError(drive.source, "the drive has no stereo frames");
  if (drive.scans.empty()) throw InputError(drive.source, "the drive has no LiDAR scans");
  if (drive.lidars.empty()) throw InputError(drive.source, "the drive has no LiDAR");
  for (std::size_t i = 1; i < drive.frames.size(); ++i) {
    if (!(drive.frames[i].timestamp_s > drive.frames[i - 1].timestamp_s)) {
      throw InputError(drive.frames[i].image,
                       "timestamps out of order: frame " +
                           std::to_string(drive.frames[i].frame_index) + " at " +
                           FormatTime(drive.frames[i].timestamp_s) + " does not come after frame " +
                           std::to_string(drive.frames[i - 1].frame_index));
    }
  }
  for (std::size_t i = 1; i < drive.scans.size(); ++i) {
    if (drive.scans[i].timestamp_s < drive.scans[i - 1].timestamp_s) {
      throw InputError(drive.scans[i].file, "timestamps out of order: scan at " +
                                                FormatTime(drive.scans[i].timestamp_s) +
                                                " comes before the scan listed above it");
    }
  }
  for (const ScanRecord& scan : drive.scans) {
    if (scan.lidar_index >= drive.lidars.size()) {
      throw InputError(scan.file, "scan names LiDAR " + std::to_string(scan.lidar_index) +
                                      " but the drive has " + std::to_string(drive.lidars.size()));
    }
  }
  if (drive.trajectory.empty()) throw InputError(drive.trajectory_file, "no poses");
  CheckTrajectoryPlausible(drive.trajectory, drive.trajectory_file);
  for (const LidarSensor& lidar : drive.lidars) {
    if (const std::string problem = RigTransformProblem(lidar.T_vehicle_lidar); !problem.empty()) {
      throw InputError(drive.source, "LiDAR " + lidar.name + "'s T_vehicle_lidar: " + problem);
    }
  }
  if (const std::string problem = RigTransformProblem(drive.initial_T_cam_vehicle);
      !problem.empty()) {
    throw InputError(drive.source, "the initial guess (" + drive.initial_guess_source + "): " + problem);
  }
  if (drive.ground_truth_T_cam_vehicle) {
    if (const std::string problem = RigTransformProblem(*drive.ground_truth_T_cam_vehicle);
        !problem.empty()) {
      throw InputError(drive.source, "the ground truth: " + problem);
    }
  }
  for (const StereoFrame& frame : drive.frames) CheckCovered(drive, frame.timestamp_s, frame.image);
  for (const ScanRecord& scan : drive.scans) CheckCovered(drive, scan.timestamp_s, scan.file);
}

}  // namespace roadcalib
