#include "calib/io/scan_file.h"

#include <cmath>
#include <fstream>
#include <system_error>
#include <vector>

#include "calib/io/input_error.h"
#include "calib/io/output_folder.h"
#include "calib/io/pcd_scan.h"

namespace roadcalib {
namespace {

std::size_t FloatsPerPoint(ScanFileFormat format) {
  return format == ScanFileFormat::kBinXyzit ? 5 : 4;
}

LidarScan ReadBin(const std::filesystem::path& file, ScanFileFormat format) {
  const std::size_t count = CountBinPoints(file, format);
  const std::size_t stride = FloatsPerPoint(format);
  std::vector<float> raw(count * stride);
  std::ifstream in(file, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(raw.data()),
               static_cast<std::streamsize>(raw.size() * sizeof(float)))) {
    throw InputError(file, "could not read " + std::to_string(count) + " points");
  }
  LidarScan scan;
  scan.points_lidar.resize(count);
  scan.intensity.resize(count);
  if (stride == 5) scan.time_offset_s.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const float* p = &raw[i * stride];
    scan.points_lidar[i] = Eigen::Vector3f(p[0], p[1], p[2]);
    scan.intensity[i] = p[3];
    if (stride == 5) scan.time_offset_s[i] = p[4];
  }
  return scan;
}

void WriteBin(const LidarScan& scan, const std::filesystem::path& file, ScanFileFormat format) {
  const std::size_t stride = FloatsPerPoint(format);
  std::vector<float> raw(scan.size() * stride);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    float* p = &raw[i * stride];
    p[0] = scan.points_lidar[i].x();
    p[1] = scan.points_lidar[i].y();
    p[2] = scan.points_lidar[i].z();
    p[3] = scan.intensity[i];
    if (stride == 5) p[4] = scan.HasPointTime() ? scan.time_offset_s[i] : 0.0F;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(raw.data()),
            static_cast<std::streamsize>(raw.size() * sizeof(float)));
  if (!out) throw InputError(file, "could not write the scan");
}

}  // namespace

std::string ToString(ScanFileFormat format) {
  switch (format) {
    case ScanFileFormat::kBinXyzi:
      return "bin (x y z intensity)";
    case ScanFileFormat::kBinXyzit:
      return "bin (x y z intensity time)";
    case ScanFileFormat::kPcd:
      return "pcd";
  }
  return "unknown";
}

std::size_t CountBinPoints(const std::filesystem::path& file, ScanFileFormat format) {
  std::error_code error;
  const auto bytes = std::filesystem::file_size(file, error);
  if (error) throw InputError(file, "scan file is missing or unreadable");
  const std::size_t point_bytes = FloatsPerPoint(format) * sizeof(float);
  if (bytes % point_bytes != 0) {
    throw InputError(file, "truncated scan: " + std::to_string(bytes) +
                               " bytes is not a multiple of the " + std::to_string(point_bytes) +
                               "-byte point (" + ToString(format) + ")");
  }
  return bytes / point_bytes;
}

LidarScan ReadScanFile(const std::filesystem::path& file, ScanFileFormat format) {
  LidarScan scan = format == ScanFileFormat::kPcd ? ReadPcdScan(file) : ReadBin(file, format);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.points_lidar[i].allFinite() || !std::isfinite(scan.intensity[i])) {
      throw InputError(file, "point " + std::to_string(i) + " is not finite");
    }
  }
  return scan;
}

void WriteScanFile(const LidarScan& scan, const std::filesystem::path& file,
                   ScanFileFormat format) {
  const std::filesystem::path partial = TemporaryName(file);  // unique per run
  if (format == ScanFileFormat::kPcd) {
    WritePcdScan(scan, partial);
  } else {
    WriteBin(scan, partial, format);
  }
  std::filesystem::rename(partial, file);
}

}  // namespace roadcalib
