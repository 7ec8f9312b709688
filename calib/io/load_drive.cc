#include "calib/io/load_drive.h"

#include <stdexcept>

#include "calib/io/input_error.h"
#include "calib/io/kitti_odometry.h"
#include "calib/io/kitti_raw.h"
#include "calib/io/native_drive.h"

namespace roadcalib {

std::optional<DriveFormat> ParseDriveFormat(const std::string& text) {
  if (text == "auto") return std::nullopt;
  for (DriveFormat format :
       {DriveFormat::kNative, DriveFormat::kKittiRaw, DriveFormat::kKittiOdometry}) {
    if (text == ToString(format)) return format;
  }
  throw std::invalid_argument("drive format '" + text +
                              "' is not one of auto, native, kitti-raw, kitti-odometry");
}

DriveFormat DetectDriveFormat(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(folder, "drive folder does not exist");
  }
  if (IsNativeDrive(folder)) return DriveFormat::kNative;
  if (IsKittiRawDrive(folder)) return DriveFormat::kKittiRaw;
  if (IsKittiOdometrySequence(folder)) return DriveFormat::kKittiOdometry;
  throw InputError(folder,
                   "not a drive: expected drive.yaml (native), oxts/ and velodyne_points/ (KITTI "
                   "raw) or calib.txt and times.txt (KITTI odometry)");
}

Drive LoadDrive(const std::filesystem::path& folder, const DriveLoadOptions& options,
                std::optional<DriveFormat> format) {
  switch (format ? *format : DetectDriveFormat(folder)) {
    case DriveFormat::kNative:
      return LoadNativeDrive(folder, options);
    case DriveFormat::kKittiRaw:
      return LoadKittiRawDrive(folder, options);
    case DriveFormat::kKittiOdometry:
      return LoadKittiOdometrySequence(folder, options);
  }
  throw std::logic_error("unhandled drive format");
}

}  // namespace roadcalib
