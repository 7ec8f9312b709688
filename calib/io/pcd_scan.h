// PCD scans through PCL. The only place in calib/io that includes PCL: keep it that way, PCL's
// headers are slow to compile and drag in Qt/VTK paths.
#pragma once

#include <filesystem>

#include "calib/io/lidar_scan.h"

namespace roadcalib {

// Reads fields x, y, z, intensity and, when present, t (seconds from the scan's stamp).
LidarScan ReadPcdScan(const std::filesystem::path& file);
// Writes a binary PCD with fields x y z intensity, and t when the scan has per-point time.
void WritePcdScan(const LidarScan& scan, const std::filesystem::path& file);

}  // namespace roadcalib
