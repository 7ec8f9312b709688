// Reading and writing scan files: KITTI-style float32 .bin (x, y, z, intensity and optionally a
// fifth float, the point's time offset in seconds) and PCD (fields x, y, z, intensity and
// optionally t). Bad files throw InputError naming the file.
#pragma once

#include <filesystem>
#include <string>

#include "calib/io/lidar_scan.h"

namespace roadcalib {

enum class ScanFileFormat {
  kBinXyzi,   // 4 float32 per point, 16 bytes (KITTI velodyne)
  kBinXyzit,  // 5 float32 per point, 20 bytes: x, y, z, intensity, time offset (s)
  kPcd,       // PCD, ASCII or binary, fields x y z intensity [t]
};

std::string ToString(ScanFileFormat format);

// Reads one scan. For .bin files the size must be a whole number of points.
LidarScan ReadScanFile(const std::filesystem::path& file, ScanFileFormat format);

// Writes one scan; a scan without per-point time written as kBinXyzit or kPcd gets none (.bin:
// zeros). Written to a temporary name and renamed, so a failed write leaves no partial file.
void WriteScanFile(const LidarScan& scan, const std::filesystem::path& file, ScanFileFormat format);

// Number of points in a .bin file from its size alone (no read); throws for truncated files.
std::size_t CountBinPoints(const std::filesystem::path& file, ScanFileFormat format);

}  // namespace roadcalib
