// roadcalib's own drive folder (docs/drive-format.md): a YAML manifest drive.yaml, a poses file
// (timestamp tx ty tz qx qy qz qw per line: T_world_vehicle), a frame list, a scan list, scans
// as float32 .bin or PCD, and PNG images. The simulator writes it; any drive can be converted.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "calib/io/drive.h"
#include "calib/io/drive_load_options.h"
#include "calib/io/output_folder.h"
#include "render/common/progress.h"

namespace roadcalib {

inline constexpr const char* kNativeManifestName = "drive.yaml";

bool IsNativeDrive(const std::filesystem::path& folder);

// Loads a native drive; options.camera 1 makes the manifest camera's partner the calibrated one.
Drive LoadNativeDrive(const std::filesystem::path& folder, const DriveLoadOptions& options);

// Writes a native drive folder incrementally, under the output rule (calib/io/output_folder.h):
// everything goes into a per-run staging folder inside FOLDER and Finish() moves it into place,
// drive.yaml last, so a run that fails or is interrupted never leaves a folder that looks
// complete; the destructor removes an unfinished run's staging folder (and FOLDER, when it
// created it).
class NativeDriveWriter {
 public:
  // Takes the name, cameras, LiDARs, initial guess and ground truth of `description` (its frames,
  // scans and trajectory are ignored). A FOLDER that holds a drive, or files roadcalib did not
  // write, is refused (InputError) unless `overwrite`; then the files of the drive are replaced
  // and those of an earlier drive roadcalib wrote there removed, nothing else.
  NativeDriveWriter(std::filesystem::path folder, const Drive& description, bool overwrite = false);
  ~NativeDriveWriter();
  NativeDriveWriter(const NativeDriveWriter&) = delete;
  NativeDriveWriter& operator=(const NativeDriveWriter&) = delete;

  // Images must match the camera model's size (8-bit grey or BGR).
  void AddFrame(int frame_index, double timestamp_s, const cv::Mat& image,
                const cv::Mat& partner_image);
  // Scans are written as .bin, with a fifth float when they have per-point time (all scans of
  // one LiDAR must agree), or as PCD when `pcd` is set.
  void AddScan(std::size_t lidar_index, double timestamp_s, const LidarScan& scan, bool pcd = false);
  void SetTrajectory(const Trajectory& trajectory);
  // Optional per-frame truth that only a simulator knows (for example kind "road_mask": 8-bit,
  // 255 on road), written as truth/KIND/NNNNNN.png; loaders ignore it, TruthImagePath finds it.
  void AddTruthImage(const std::string& kind, int frame_index, const cv::Mat& image);
  // A text file beside the manifest (for example how the drive was made); loaders ignore it.
  void AddSideFile(const std::string& name, const std::string& text);
  // Writes the manifest and lists, then moves the folder into place. Returns its path.
  std::filesystem::path Finish();

 private:
  std::filesystem::path folder_;
  std::unique_ptr<OutputFolder> output_;  // locked from construction to Finish()
  std::filesystem::path staging_;
  Drive description_;
  bool finished_ = false;
  std::vector<int> lidar_point_time_;  // -1 unknown, 0 no, 1 yes
  std::vector<std::string> frame_lines_;
  std::vector<std::string> scan_lines_;
  std::size_t scan_count_ = 0;
};

// Where a native drive keeps truth image KIND of a frame (it may not exist).
std::filesystem::path TruthImagePath(const Drive& drive, const std::string& kind, int frame_index);

// Converts a loaded drive (frame range and azimuth crop applied) into a native folder.
std::filesystem::path WriteNativeDrive(const Drive& drive, const std::filesystem::path& folder,
                                       bool overwrite = false,
                                       const ProgressCallback& progress = nullptr);

}  // namespace roadcalib
