// One entry point for every drive format.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "calib/io/drive.h"
#include "calib/io/drive_load_options.h"

namespace roadcalib {

// Parses "auto", "native", "kitti-raw" or "kitti-odometry"; nullopt for auto. Throws
// std::invalid_argument for anything else.
std::optional<DriveFormat> ParseDriveFormat(const std::string& text);

// Recognises the format of a folder; throws InputError naming it when it is none of them.
DriveFormat DetectDriveFormat(const std::filesystem::path& folder);

// Loads a drive of the given (or detected) format. Bad input throws InputError.
Drive LoadDrive(const std::filesystem::path& folder, const DriveLoadOptions& options,
                std::optional<DriveFormat> format = std::nullopt);

}  // namespace roadcalib
